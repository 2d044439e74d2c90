# issue 16: an impossible date
time: {duration: 1}
description: 2010-13-45
