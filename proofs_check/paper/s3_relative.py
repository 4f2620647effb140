"""The claims of Section 3, "Relative-periodic solutions in rectilinear locomotion" (sec:relative).

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "3. Relative-periodic solutions in rectilinear locomotion"

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="eq:2n_system", kind=Kind.EQUATION, section=SECTION, title="The first-order system in R^{2n}",
        printed=r"\dot{x}= v,\qquad \dot v=-\mathbb{M}^{-1}F(t,v)-\mathbb{M}^{-1}\A x +\mathbb{M}^{-1} \ell(t)",
        uses=("eqcrawl", "eq:Aenergy"),
        # row i of Phi(t, x, v): x_i' and v_i' (M is diagonal, so M^{-1} y has rows y_i/m_i)
        parts=(Part("velocity", "v_i", ("v_i", "n"), line=287),
               Part("acceleration", "-F_i/m_i - Ax_i/m_i + ell_i/m_i", ("F_i", "m_i", "Ax_i", "ell_i", "n"), line=288)),
    ),
    Statement(
        id="eq:symmetryaction", kind=Kind.EQUATION, section=SECTION, title="Invariance under translations",
        printed=(r"\Phi(t, x,v)=\Phi(t, \Gamma_g (x,v)),\quad \Gamma_g(x,v)=(x+g\mathds{1}_n,v),"
                 r"\ \text{for every } (t,x,v,g)"),
        uses=("eq:2n_system",),
        # row i of Gamma_g(x, v) = (x + g 1_n, v): the claim is Phi(t, Gamma_g(x, v)) = Phi(t, x, v)
        parts=(Part("shift_x", "x_i + g", ("x_i", "v_i", "g"), line=291),
               Part("shift_v", "v_i", ("v_i", "x_i", "g"), line=291)),
    ),
    Statement(
        id="eq:reduced", kind=Kind.EQUATION, section=SECTION, title="The reduced system",
        printed=r"\dot{z}= P v,\qquad \mathbb{M}\dot v+F(t,v)+P^\top\Ash  z - \ell(t)=0",
        uses=("eq:2n_system", "eq:symmetryaction"),
        # row i of z' = P v, and row i of the left-hand side of the second equation (claimed = 0)
        parts=(Part("shape_rate", "v_next - v_i", ("v_next", "v_i"), line=306),
               Part("momentum", "m_i*vdot_i + F_i + PtAz_i - ell_i", ("m_i", "vdot_i", "F_i", "PtAz_i", "ell_i"),
                    line=307)),
    ),
    Statement(
        id="def:relativeperiodic", kind=Kind.DEFINITION, section=SECTION, title="Relative-periodic solution",
        printed=(r"A solution $x$ of \eqref{eqcrawl} is relative-periodic if and only if $(P x, \dot x)$ is a periodic "
                 r"solution of \eqref{eq:reduced}. [\dots] if $\hat x$ is relative $T$-periodic, then $(x^*(T),\dot "
                 r"x^*(T))=\Gamma_g(x^*(0),\dot x^*(0))$ for some $g\in G$"),
        uses=("eq:reduced",),
    ),
    Statement(
        id="lemma:reconst", kind=Kind.LEMMA, section=SECTION, title="Reconstruction",
        printed=(r"Given a solution $(z^*,v^*)$ of \eqref{eq:reduced}, there exists a solution $x^*$ of \eqref{eqcrawl} "
                 r"with $(Px^*,\dot x^*)=(z^*,v^*)$. If $(z^*,v^*)$ is $T$-periodic, $x^*$ is relative $T$-periodic "
                 r"with geometric phase \eqref{eq:reconstruction}."),
        uses=("eq:reduced",),
    ),
    Statement(
        id="eq:reconstruction", kind=Kind.EQUATION, section=SECTION, title="The reconstruction equation",
        printed=(r"g^*= \int_{0}^{T}v_1(t)\dd t\quad\text{(well defined: }\int_{0}^{T}v_1 =\cdots= "
                 r"\int_{0}^{T}v_n\text{)}"),
        uses=("lemma:reconst",),
        # the geometric phase g* in V_i = int_0^T v_i(t) dt
        parts=(Part("phase", "V1", ("V1", "V2"), line=329),),
    ),
    Statement(
        id="def:asympt_gait", kind=Kind.DEFINITION, section=SECTION, title="Unique, globally asymptotically stable, relative-periodic behaviour",
        printed=(r"i) \eqref{eqcrawl} has a relative-periodic solution $x^*$ and all others are $\Gamma_g x^*$; "
                 r"ii) every solution $\xi$ satisfies \eqref{eq:conv_shape}, \eqref{eq:conv_vel}"),
    ),
    Statement(
        id="eq:conv_shape", kind=Kind.DEFINITION, section=SECTION, title="Convergence of the shape",
        printed=r"\lim_{t\to +\infty}P  (x^*(t)-\xi(t))=0",
    ),
    Statement(
        id="eq:conv_vel", kind=Kind.DEFINITION, section=SECTION, title="Convergence of the velocities",
        printed=r"\lim_{t\to +\infty}  \dot{x}^*(t)-\dot{\xi}(t)= 0",
    ),
)
