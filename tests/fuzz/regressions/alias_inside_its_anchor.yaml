# Found by the fuzzer: x1 names itself inside its own anchor (&x1 [.., *x1, ..]),
# a cycle in the parsed document. Once a stack overflow in the duplicate-key
# check; now refused as nesting deeper than 64 levels.
# Ten aliases of ten hang
# (the duplicate-key check walked every expanded value); now refused at once.
name: a
robots: [panda]
x0: &x0 [1,1,1,1,1,1,1,1,1,1]
x1: &x1 [*x0,*x0,*x0,*x0,*x1,*x0,*x0,*x0,*x0,*x0]
x2: &x2 [*x1,*x1,*x1,*x1,*x1,damping,*x1,*x1,*x1]
x3: &x3 [*x2,*x2,*x2,*x2,*x2,*x2,*x2,*x2,*x2,*x2]
x3: &x4 [*x3,*x3,*x3,*x3,*x3,*x3,*x3,*x3,*x3,*x3]
x5: &x5 [*x4,*x4,*x4,*x4,*x4,*x4,*x4,*x4,*x4,*x4]
x6: &x6 [*x5,*x5,*x5,*x5,*x5,*x5,*x5,*x5,*x5,*x5]
x7: &x7 [*x6,*x6,*x6,*x6,*x6,*x6,*x6,*x6,*x6,*x6]
x8: &x8 [*x7,*x7,*x7,*x7,*x7,*x7,7*x,*x7,*x7,*x7]
steps: []
