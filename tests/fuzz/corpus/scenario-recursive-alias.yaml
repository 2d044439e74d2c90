# issue 16: an alias inside itself
time: {duration: 1}
description: &a [*a]
