"""The claims of Section 4, "A Massera-type Theorem" (sec:massera), up to Example ex:resonance (s4_resonance.py).

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "4. A Massera-type Theorem"
_BASE = ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5")

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="th:Massera_red", kind=Kind.THEOREM, section=SECTION, title="Massera-type theorem, reduced dynamics",
        printed=(r"Suppose (A1)--(A5) and that \eqref{eq:reduced} admits a solution $(z^\circ,v^\circ)$ bounded on "
                 r"$[0,+\infty)$. Then \eqref{eq:reduced} admits a $T$-periodic solution $(z^*,v^*)$, and every solution "
                 r"$(z,v)$ satisfies $\lim_{t\to +\infty}\norm{z^*(t)-z(t)}+\norm{v^*(t)-v(t)}=0$."),
        uses=_BASE + ("th:contrazione",),
        predicts="if one solution is bounded, a T-periodic solution of the reduced system attracts all solutions",
    ),
    Statement(
        id="cor:Massera_loc", kind=Kind.COROLLARY, section=SECTION, title="Massera-type theorem, locomotion model",
        printed=(r"Suppose (A1)--(A5) and that \eqref{eqcrawl} admits a solution $x^\circ\in W^{2,1}_\mathrm{loc}"
                 r"([0,+\infty),\R^{2n})$ bounded in shape and velocity. Then \eqref{eqcrawl} admits a unique, globally "
                 r"asymptotically stable, relative $T$-periodic behaviour (Definition~\ref{def:asympt_gait})."),
        uses=_BASE + ("th:Massera_red", "lemma:reconst", "def:asympt_gait"),
        # x° in W^{2,1}_loc([0, +oo), R^dimension)
        parts=(Part("dimension", "2*n", ("n",), line=385, corrected="n"),),
        predicts="if one solution is bounded in shape and velocity, a unique globally attracting relative-periodic gait",
    ),
    Statement(
        id="th:contrazione", kind=Kind.THEOREM, section=SECTION, title="Contraction of the reduced dynamics",
        printed=(r"Assume (A1)--(A5). Let $(z,v)$ and $(\zeta,w)$ be two solutions of \eqref{eq:reduced} with $v$ "
                 r"bounded, $\abs{v(t)}<C_v$. Then $z(t)-\zeta(t)\to0$ \eqref{eq:convform} and $v(t)-w(t)\to 0$ "
                 r"\eqref{eq:convelo}."),
        uses=_BASE + ("eq:defE", "eq:dotEb", "stmt:psi-bound", "eq:conv_integral", "eq:F_estimate", "eq:integral_est"),
        predicts="any two solutions, one with bounded velocity, converge to each other in shape and velocity",
    ),
    Statement(
        id="eq:convform", kind=Kind.EQUATION, section=SECTION, title="Convergence of the shapes of two solutions",
        printed=r"\lim_{t\to +\infty}z(t)-\zeta(t)=0",
        uses=("th:contrazione",),
    ),
    Statement(
        id="eq:convelo", kind=Kind.EQUATION, section=SECTION, title="Convergence of the velocities of two solutions",
        printed=r"\lim_{t\to +\infty}  v(t)-w(t)= 0",
        uses=("th:contrazione",),
    ),
    Statement(
        id="eq:defE", kind=Kind.DEFINITION, section=SECTION, title="The Lyapunov function E",
        printed=r"E(z,\zeta,v,w)\coloneqq\frac{\norm{v-w}^2_{\mathbb{M}}}{2}+\frac{\norm{z-\zeta}^2_{\Ash}}{2}",
        uses=("stmt:norm-M",),
        # E in the squared norms; judged by what it is for: along two solutions E' is eq:dotEb's value
        parts=(Part("E", "nv_M/2 + nz_A/2", ("nv_M", "nz_A", "n"), line=407),),
    ),
    Statement(
        id="eq:dotE", kind=Kind.EQUATION, section=SECTION, title="Derivative of E",
        printed=r"\dot E=\langle \mathbb{M}(\dot v-\dot w), v-w\rangle+ \langle \Ash(z-\zeta), \dot z-\dot \zeta\rangle",
        uses=("eq:defE",),
        # d/dt E (eq:defE) by the chain rule, in the two inner products it is printed with
        parts=(Part("dotE", "ip_Mdv + ip_Adz", ("ip_Mdv", "ip_Adz", "n"), line=411),),
    ),
    Statement(
        id="eq:deriv1", kind=Kind.EQUATION, section=SECTION, title="The kinetic part of the derivative of E",
        printed=(r"\langle \mathbb{M}(\dot v-\dot w), v- w\rangle=-\langle F(t,v)-F(t, w), v- w\rangle-\langle P^\top "
                 r"\Ash (z-\zeta) , v- w\rangle"),
        uses=("eq:reduced",),
        # the right-hand side, equal to <M(v' - w'), v - w> along two solutions of eq:reduced
        parts=(Part("kinetic", "-ip_F - ip_PA", ("ip_F", "ip_PA", "n"), line=415),),
    ),
    Statement(
        id="eq:dotEb", kind=Kind.EQUATION, section=SECTION,
        title="E decreases (the paper's \"suitable C_M\" is checked as C_M = 1/max m_i)",
        printed=(r"\dot E=-\langle F(t,v)-F(t, w), v- w\rangle\leq -\hat \mu\norm{v- w}^2\leq -\hat \mu C_{\mathbb{M}}"
                 r"\norm{v- w}_{\mathbb{M}}^2"),
        uses=("eq:dotE", "eq:deriv1", "hyp:A4"),
        # the chain E' = value <= first_bound <= second_bound, link by link
        parts=(Part("value", "-ip_F", ("ip_F", "ip_PA"), line=420),
               Part("first_bound", "-mu_hat*nv", ("mu_hat", "nv"), line=420),
               Part("second_bound", "-mu_hat*C_M*nv_M", ("mu_hat", "C_M", "nv_M", "nv"), line=420)),
    ),
    Statement(
        id="stmt:psi-bound", kind=Kind.STATEMENT, section=SECTION, title="The bound on the derivative of psi",
        printed=(r"\psi\coloneqq \hat \mu C_{\mathbb{M}} \norm{v- w}^2_{\mathbb{M}},\qquad \dot\psi\leq - 2\hat \mu "
                 r"C_{\mathbb{M}}\langle P^\top\Ash(z-\zeta), v- w\rangle,\qquad \dot\psi\leq B"),
        uses=("eq:deriv1", "hyp:A4", "eq:dotEb"),
        # psi, and the claim psi' <= majorant along two solutions under (A4) (psi' <= B is not a formula)
        parts=(Part("psi", "mu_hat*C_M*nv_M", ("mu_hat", "C_M", "nv_M", "n"), line=426),
               Part("majorant", "-2*mu_hat*C_M*ip_PA", ("mu_hat", "C_M", "ip_PA", "nv_M", "nv", "n"), line=431)),
    ),
    Statement(
        id="eq:doublereduced", kind=Kind.EQUATION, section=SECTION, title="Two copies of the reduced system",
        printed=(r"\dot{z}= P v,\ \mathbb{M}\dot v+F(t,v)+P^\top\Ash  z - \ell(t)=0,\ \dot{\zeta}= P w,\ "
                 r"\mathbb{M}\dot w+F(t,w)+P^\top\Ash  \zeta - \ell(t)=0"),
        uses=("eq:reduced",),
    ),
    Statement(
        id="eq:shape_comp_conv", kind=Kind.EQUATION, section=SECTION, title="Weak convergence of the shapes",
        printed=(r"\lim_{t\to+\infty}\Theta_i(t)=\lim_{t\to+\infty}\int_t^{t+\alpha}\left[z_i(s)-\zeta_i(s)\right]"
                 r"\dd s =0\quad (0<\alpha<T)"),
        uses=("eq:conv_integral", "eq:F_estimate"),
    ),
    Statement(
        id="eq:conv_integral", kind=Kind.EQUATION, section=SECTION, title="The integrated i-th component",
        printed=(r"0=\int_{t}^{t+\alpha}\left[ m_i\bigl(\dot v_i(s)-\dot w_i(s)\bigr)+F_i(s,v_i)-F_i(s,w_i) +e_i^\top "
                 r"P^\top\Ash \bigl(z(s)-\zeta(s)\bigr)\right] \dd s"),
        uses=("eq:doublereduced",),
        # the i-th component of (second - fourth line of eq:doublereduced), the integrand
        parts=(Part("integrand", "m_i*dvdot_i + dF_i + cpl_i", ("m_i", "dvdot_i", "dF_i", "cpl_i", "n"), line=463),),
    ),
    Statement(
        id="eq:F_estimate", kind=Kind.EQUATION, section=SECTION, title="The friction estimate",
        printed=(r"\int_t^{t+\alpha}\abs{F_i(s,v_i(s))-F_i(s,w_i(s))}\dd s \leq \alpha \Lambda_K \epsilon,\qquad "
                 r"\abs{e_i^\top P^\top \Ash\Theta(t)}\leq \left(2m_i+\alpha\Lambda_K\right)\epsilon"),
        uses=("hyp:A2", "eq:convelo"),
        # the two bounds, for |v_i - w_i| < epsilon on [t, t + alpha] and |F_i(v) - F_i(w)| <= Lambda_K |v - w|
        parts=(Part("friction_bound", "alpha*Lambda_K*epsilon", ("alpha", "Lambda_K", "epsilon", "m_i"), line=471),
               Part("coupling_bound", "(2*m_i + alpha*Lambda_K)*epsilon", ("alpha", "Lambda_K", "epsilon", "m_i"),
                    line=481)),
    ),
    Statement(
        id="eq:integral_est", kind=Kind.EQUATION, section=SECTION, title="The integral estimate",
        printed=(r"\int_{t_h}^{t_h+\alpha}\abs{z_i(s)-\zeta_i(s)}\dd s>\alpha\left( \abs{z_i(t_h)-\zeta_i(t_h)}-"
                 r"\frac{c\alpha}{2}\right)>\alpha\left(\delta-\frac{\delta}{2}\right)=\frac{\alpha\delta}{2}>0"),
        uses=("eq:shape_comp_conv",),
        # the choice 0 < alpha < alpha_max, and the lower bound of the integral (|z_i' - zeta_i'| < c, d0 > delta)
        parts=(Part("alpha_max", "delta/c", ("delta", "c"), line=484),
               Part("lower", "alpha*(d0 - c*alpha/2)", ("alpha", "c", "d0", "delta"), line=486)),
    ),
    Statement(
        id="cor:contrazione_lip", kind=Kind.COROLLARY, section=SECTION, title="Contraction under global Lipschitz friction",
        printed=(r"Assume (A1)--(A5). Let $(z,v)$ and $(\xi,w)$ be two solutions of \eqref{eq:reduced} and assume "
                 r"each $F_i$ globally Lipschitz in $v$ with constant $C_F$. Then \eqref{eq:conv_shape}--"
                 r"\eqref{eq:conv_vel} hold."),
        uses=_BASE + ("th:contrazione",),
        predicts="any two solutions converge to each other in shape and velocity",
        assumes=("global Lipschitz",),
        # the solutions the conclusion speaks of: eq:conv_shape-eq:conv_vel are P(x* - xi) -> 0, x*' - xi' -> 0
        parts=(Part("concluded_about", "x*, xi", line=494, corrected="z, xi, v, w", kind="names"),),
    ),
)
