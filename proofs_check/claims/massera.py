"""Claims of Section 4, "A Massera-type Theorem" (sec:massera), with Example ex:resonance."""

from proofs_check.claims.registry import Claim, certified, numeric, prop, symbolic
from proofs_check.checks.numeric.massera import check_contraction, check_contraction_lip, check_massera_loc, check_massera_red
from proofs_check.checks.numeric.resonance import check_nonresonant, check_resonance_bound, check_unbounded_minus, check_unbounded_plus
from proofs_check.checks.properties.massera import check_prop_contraction

from proofs_check.checks.certified.massera import check_cubic_periodic_orbit_certified
from proofs_check.checks.certified.resonance import check_res_alpha_certified
from proofs_check.checks.symbolic.massera import check_contrazione_lip_refs, check_conv_integral, check_dotE, check_integral_est, check_massera_loc_space, check_psi_bound
from proofs_check.checks.symbolic.resonance import check_displacement, check_example2, check_res_alpha, check_res_bound, check_res_green, check_res_integral, check_res_osc, check_res_th
from proofs_check.results import Kind

SECTION = "4. A Massera-type Theorem"
_BASE = ("hyp:A1", "hyp:A2", "hyp:A3", "hyp:A4", "hyp:A5")

CLAIMS: tuple[Claim, ...] = (
    Claim(
        id="th:Massera_red", kind=Kind.THEOREM, section=SECTION, title="Massera-type theorem, reduced dynamics",
        printed=(r"Suppose (A1)--(A5) and that \eqref{eq:reduced} admits a solution $(z^\circ,v^\circ)$ bounded on "
                 r"$[0,+\infty)$. Then \eqref{eq:reduced} admits a $T$-periodic solution $(z^*,v^*)$, and every solution "
                 r"$(z,v)$ satisfies $\lim_{t\to +\infty}\norm{z^*(t)-z(t)}+\norm{v^*(t)-v(t)}=0$."),
        uses=_BASE + ("th:contrazione",),
        checks=(certified(check_cubic_periodic_orbit_certified), numeric(check_massera_red),),
    ),
    Claim(
        id="cor:Massera_loc", kind=Kind.COROLLARY, section=SECTION, title="Massera-type theorem, locomotion model",
        printed=(r"Suppose (A1)--(A5) and that \eqref{eqcrawl} admits a solution $x^\circ\in W^{2,1}_\mathrm{loc}"
                 r"([0,+\infty),\R^{2n})$ bounded in shape and velocity. Then \eqref{eqcrawl} admits a unique, globally "
                 r"asymptotically stable, relative $T$-periodic behaviour (Definition~\ref{def:asympt_gait})."),
        uses=_BASE + ("th:Massera_red", "lemma:reconst", "def:asympt_gait"),
        checks=(numeric(check_massera_loc), symbolic(check_massera_loc_space),),
    ),
    Claim(
        id="th:contrazione", kind=Kind.THEOREM, section=SECTION, title="Contraction of the reduced dynamics",
        printed=(r"Assume (A1)--(A5). Let $(z,v)$ and $(\zeta,w)$ be two solutions of \eqref{eq:reduced} with $v$ "
                 r"bounded, $\abs{v(t)}<C_v$. Then $z(t)-\zeta(t)\to0$ \eqref{eq:convform} and $v(t)-w(t)\to 0$ "
                 r"\eqref{eq:convelo}."),
        uses=_BASE + ("eq:defE", "eq:dotEb", "stmt:psi-bound", "eq:conv_integral", "eq:F_estimate", "eq:integral_est"),
        checks=(numeric(check_contraction), prop(check_prop_contraction),),
    ),
    Claim(
        id="eq:convform", kind=Kind.EQUATION, section=SECTION, title="Convergence of the shapes of two solutions",
        printed=r"\lim_{t\to +\infty}z(t)-\zeta(t)=0", uses=("th:contrazione",),
        checks=(numeric(check_contraction),),
    ),
    Claim(
        id="eq:convelo", kind=Kind.EQUATION, section=SECTION, title="Convergence of the velocities of two solutions",
        printed=r"\lim_{t\to +\infty}  v(t)-w(t)= 0", uses=("th:contrazione",),
        checks=(numeric(check_contraction),),
    ),
    Claim(
        id="eq:defE", kind=Kind.DEFINITION, section=SECTION, title="The Lyapunov function E",
        printed=r"E(z,\zeta,v,w)\coloneqq\frac{\norm{v-w}^2_{\mathbb{M}}}{2}+\frac{\norm{z-\zeta}^2_{\Ash}}{2}",
        uses=("stmt:norm-M",),
        checks=(symbolic(check_dotE),),
    ),
    Claim(
        id="eq:dotE", kind=Kind.EQUATION, section=SECTION, title="Derivative of E",
        printed=r"\dot E=\langle \mathbb{M}(\dot v-\dot w), v-w\rangle+ \langle \Ash(z-\zeta), \dot z-\dot \zeta\rangle",
        uses=("eq:defE",),
        checks=(symbolic(check_dotE),),
    ),
    Claim(
        id="eq:deriv1", kind=Kind.EQUATION, section=SECTION, title="The kinetic part of the derivative of E",
        printed=(r"\langle \mathbb{M}(\dot v-\dot w), v- w\rangle=-\langle F(t,v)-F(t, w), v- w\rangle-\langle P^\top "
                 r"\Ash (z-\zeta) , v- w\rangle"),
        uses=("eq:reduced",),
        checks=(symbolic(check_dotE),),
    ),
    Claim(
        id="eq:dotEb", kind=Kind.EQUATION, section=SECTION, title="E decreases",
        printed=(r"\dot E=-\langle F(t,v)-F(t, w), v- w\rangle\leq -\hat \mu\norm{v- w}^2\leq -\hat \mu C_{\mathbb{M}}"
                 r"\norm{v- w}_{\mathbb{M}}^2"),
        uses=("eq:dotE", "eq:deriv1", "hyp:A4"),
        checks=(symbolic(check_dotE),),
    ),
    Claim(
        id="stmt:psi-bound", kind=Kind.STATEMENT, section=SECTION, title="The bound on the derivative of psi",
        printed=(r"\psi\coloneqq \hat \mu C_{\mathbb{M}} \norm{v- w}^2_{\mathbb{M}},\qquad \dot\psi\leq - 2\hat \mu "
                 r"C_{\mathbb{M}}\langle P^\top\Ash(z-\zeta), v- w\rangle,\qquad \dot\psi\leq B"),
        uses=("eq:deriv1", "hyp:A4", "eq:dotEb"),
        checks=(symbolic(check_psi_bound),),
    ),
    Claim(
        id="eq:doublereduced", kind=Kind.EQUATION, section=SECTION, title="Two copies of the reduced system",
        printed=(r"\dot{z}= P v,\ \mathbb{M}\dot v+F(t,v)+P^\top\Ash  z - \ell(t)=0,\ \dot{\zeta}= P w,\ "
                 r"\mathbb{M}\dot w+F(t,w)+P^\top\Ash  \zeta - \ell(t)=0"),
        uses=("eq:reduced",),
        checks=(symbolic(check_conv_integral),),
    ),
    Claim(
        id="eq:shape_comp_conv", kind=Kind.EQUATION, section=SECTION, title="Weak convergence of the shapes",
        printed=(r"\lim_{t\to+\infty}\Theta_i(t)=\lim_{t\to+\infty}\int_t^{t+\alpha}\left[z_i(s)-\zeta_i(s)\right]"
                 r"\dd s =0\quad (0<\alpha<T)"),
        uses=("eq:conv_integral", "eq:F_estimate"),
        checks=(symbolic(check_conv_integral),),
    ),
    Claim(
        id="eq:conv_integral", kind=Kind.EQUATION, section=SECTION, title="The integrated i-th component",
        printed=(r"0=\int_{t}^{t+\alpha}\left[ m_i\bigl(\dot v_i(s)-\dot w_i(s)\bigr)+F_i(s,v_i)-F_i(s,w_i) +e_i^\top "
                 r"P^\top\Ash \bigl(z(s)-\zeta(s)\bigr)\right] \dd s"),
        uses=("eq:doublereduced",),
        checks=(symbolic(check_conv_integral),),
    ),
    Claim(
        id="eq:F_estimate", kind=Kind.EQUATION, section=SECTION, title="The friction estimate",
        printed=(r"\int_t^{t+\alpha}\abs{F_i(s,v_i(s))-F_i(s,w_i(s))}\dd s \leq \alpha \Lambda_K \epsilon,\qquad "
                 r"\abs{e_i^\top P^\top \Ash\Theta(t)}\leq \left(2m_i+\alpha\Lambda_K\right)\epsilon"),
        uses=("hyp:A2", "eq:convelo"),
        checks=(symbolic(check_conv_integral),),
    ),
    Claim(
        id="eq:integral_est", kind=Kind.EQUATION, section=SECTION, title="The integral estimate",
        printed=(r"\int_{t_h}^{t_h+\alpha}\abs{z_i(s)-\zeta_i(s)}\dd s>\alpha\left( \abs{z_i(t_h)-\zeta_i(t_h)}-"
                 r"\frac{c\alpha}{2}\right)>\alpha\left(\delta-\frac{\delta}{2}\right)=\frac{\alpha\delta}{2}>0"),
        uses=("eq:shape_comp_conv",),
        checks=(symbolic(check_integral_est),),
    ),
    Claim(
        id="cor:contrazione_lip", kind=Kind.COROLLARY, section=SECTION, title="Contraction under global Lipschitz friction",
        printed=(r"Assume (A1)--(A5). Let $(z,v)$ and $(\xi,w)$ be two solutions of \eqref{eq:reduced} and assume "
                 r"each $F_i$ globally Lipschitz in $v$ with constant $C_F$. Then \eqref{eq:conv_shape}--"
                 r"\eqref{eq:conv_vel} hold."),
        uses=_BASE + ("th:contrazione",),
        checks=(numeric(check_contraction_lip), symbolic(check_contrazione_lip_refs),),
    ),
    Claim(
        id="ex:resonance", kind=Kind.EXAMPLE, section=SECTION, title="Resonance: unbounded shape and velocity",
        printed=(r"$n=2$, $m_1=m_2=1$, $\Ash= k$, $L_1(t)=A\cos(\sqrt{2k} t)$, $F_i$ satisfying (A1), (A2), (A3), "
                 r"(A4$^*$) and \eqref{eq:bound}: all solutions have unbounded shape (\eqref{eq:unboundedplus}, "
                 r"\eqref{eq:unboundedminus}) and unbounded velocity."),
        uses=("eq:bound", "eq:example2", "eq:res_osc", "stmt:res-green", "stmt:res-integral", "stmt:res-th"),
        checks=(symbolic(check_res_th), numeric(check_unbounded_plus), numeric(check_unbounded_minus),),
    ),
    Claim(
        id="eq:bound", kind=Kind.HYPOTHESIS, section=SECTION, title="Bounded friction",
        printed=r"\abs{F_1(t,v_1)}+\abs{F_2(t,v_2)}\leq\alpha \in (0, kA),\quad (t,v_1,v_2)\in\R\times \R\times\R",
        checks=(symbolic(check_res_alpha),),
    ),
    Claim(
        id="eq:example2", kind=Kind.EQUATION, section=SECTION, title="The resonant system",
        printed=(r"\ddot{x}_1=-F_1(t,\dot{x}_1)+k(x_2-x_1)-kA\cos (\sqrt{2k}t),\quad \ddot{x}_2=-F_2(t,\dot{x}_2)+"
                 r"k(x_1-x_2)+kA\cos(\sqrt{2k} t)"),
        uses=("eqcrawl", "eq:Aenergy"),
        checks=(symbolic(check_example2),),
    ),
    Claim(
        id="eq:res_osc", kind=Kind.EQUATION, section=SECTION, title="The forced oscillator of the shape",
        printed=r"\ddot{w}+2kw=p(t)+2kA\cos(\sqrt{2k} t),\qquad p(t)\coloneqq -F_2(t,\dot{x}_2(t))+F_1(t,\dot{x}_1(t))",
        uses=("eq:example2",),
        checks=(symbolic(check_res_osc),),
    ),
    Claim(
        id="eq:unboundedplus", kind=Kind.EQUATION, section=SECTION, title="The shape is unbounded above",
        printed=r"\limsup_{t\to +\infty} w(t)=+\infty", uses=("stmt:res-th",),
        checks=(symbolic(check_res_th), numeric(check_unbounded_plus),),
    ),
    Claim(
        id="eq:unboundedminus", kind=Kind.EQUATION, section=SECTION, title="The shape is unbounded below",
        printed=r"\liminf_{t\to +\infty}  w(t)=-\infty", uses=("stmt:res-th",),
        checks=(symbolic(check_res_th), numeric(check_unbounded_minus),),
    ),
    Claim(
        id="stmt:res-green", kind=Kind.STATEMENT, section=SECTION, title="Variation of constants for eq:res_osc",
        printed=(r"w(t)=w_h(t)+\int_0^t \sin(\sqrt{2k}(t-s))[p(s)+2kA\cos(\sqrt{2k} s)]\,ds,\quad w_h(t)=C_1"
                 r"\cos(\sqrt{2k} t)+C_2\sin(\sqrt{2k} t)"),
        uses=("eq:res_osc",),
        checks=(symbolic(check_res_green),),
    ),
    Claim(
        id="stmt:res-integral", kind=Kind.STATEMENT, section=SECTION, title="The resonant integral and the two-sided bound",
        printed=(r"\int_0^t \sin(\sqrt{2k}(t-s))\cos(\sqrt{2k} t)\,ds=\frac{t}{2}\sin(\sqrt{2k} t);\quad"
                 r"(-\alpha+ kA\sin(\sqrt{2k}t))t+w_h(t)\leq w(t)\leq (\alpha+ kA\sin(\sqrt{2k}t))t+w_h(t)"),
        uses=("stmt:res-green", "eq:bound"),
        checks=(symbolic(check_res_integral), symbolic(check_res_bound), numeric(check_resonance_bound),),
    ),
    Claim(
        id="stmt:res-th", kind=Kind.STATEMENT, section=SECTION, title="The sequences t_h and tau_h",
        printed=(r"t_h\coloneqq \frac{1}{\sqrt{2k}}(2h+1/2)\pi:\ \lim_{h\to +\infty}w(t_h)=+\infty;\quad "
                 r"\tau_h\coloneqq t_h+\frac{\pi}{\sqrt{2k}}:\ \lim_{h\to+\infty} w(\tau_h)=-\infty"),
        uses=("stmt:res-integral",),
        checks=(symbolic(check_res_th),),
    ),
    Claim(
        id="stmt:res-alpha", kind=Kind.STATEMENT, section=SECTION, title="The bound alpha of the simulated law",
        printed=(r"k=2,\ A=3,\ F_1=F_2=\tfrac{1}{4}\arctan(v)(5-\arctan(v)):\quad \alpha=\frac{5}{4}\pi+"
                 r"\frac{\pi^2}{8}\in (0,6)"),
        uses=("eq:bound",),
        checks=(symbolic(check_res_alpha), certified(check_res_alpha_certified),),
    ),
    Claim(
        id="stmt:nonresonant", kind=Kind.REMARK, section=SECTION, title="Off resonance a periodic attractor seems to exist",
        printed=(r"If we eliminate the resonance \dots considering for example $L_1(t)=\cos(t)$, the numerical "
                 r"simulations \dots suggest the possible existence of a global periodic attractor."),
        uses=("ex:resonance",),
        checks=(numeric(check_nonresonant),),
    ),
    Claim(
        id="rem:displacement", kind=Kind.REMARK, section=SECTION, title="Positions as displacements",
        printed=(r"Any choice of the reference configuration $\xi$ leads to the very same dynamics \eqref{eqcrawl}, "
                 r"up to embedding the constant $\xi_{i+1}-\xi_i$ in $L_i(t)$."),
        uses=("eqcrawl", "eq:Aenergy"),
        checks=(symbolic(check_displacement),),
    ),
)
