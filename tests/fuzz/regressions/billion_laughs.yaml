# Ten aliases of ten aliases, eight deep: 10^9 values from 400 bytes. Once a hang
# (the duplicate-key check walked every expanded value); now refused at once.
name: a
robots: [panda]
x0: &x0 [1,1,1,1,1,1,1,1,1,1]
x1: &x1 [*x0,*x0,*x0,*x0,*x0,*x0,*x0,*x0,*x0,*x0]
x2: &x2 [*x1,*x1,*x1,*x1,*x1,*x1,*x1,*x1,*x1,*x1]
x3: &x3 [*x2,*x2,*x2,*x2,*x2,*x2,*x2,*x2,*x2,*x2]
x4: &x4 [*x3,*x3,*x3,*x3,*x3,*x3,*x3,*x3,*x3,*x3]
x5: &x5 [*x4,*x4,*x4,*x4,*x4,*x4,*x4,*x4,*x4,*x4]
x6: &x6 [*x5,*x5,*x5,*x5,*x5,*x5,*x5,*x5,*x5,*x5]
x7: &x7 [*x6,*x6,*x6,*x6,*x6,*x6,*x6,*x6,*x6,*x6]
x8: &x8 [*x7,*x7,*x7,*x7,*x7,*x7,*x7,*x7,*x7,*x7]
steps: []
