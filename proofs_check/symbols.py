"""The free symbols that model expressions may use: time t, velocity v, link index i, chain length n."""

import sympy as sp

#: time
T = sp.Symbol("t", real=True)
#: scalar velocity of a block (the argument of a friction law)
V = sp.Symbol("v", real=True)
#: index of a link, 1..n-1, in a rest-length template L_i(t)
I_SYM = sp.Symbol("i", integer=True, positive=True)
#: number of blocks, in a rest-length template
N_SYM = sp.Symbol("n", integer=True, positive=True)
