# issue 16: a 0.5 KB alias bomb (nine levels of nine aliases)
time: {duration: 1}
b0: &b0 [x, x, x, x, x, x, x, x, x]
b1: &b1 [*b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0, *b0]
b2: &b2 [*b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1, *b1]
b3: &b3 [*b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2, *b2]
b4: &b4 [*b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3, *b3]
b5: &b5 [*b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4, *b4]
b6: &b6 [*b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5, *b5]
b7: &b7 [*b6, *b6, *b6, *b6, *b6, *b6, *b6, *b6, *b6]
b8: &b8 [*b7, *b7, *b7, *b7, *b7, *b7, *b7, *b7, *b7]
