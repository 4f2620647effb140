"""The claims of Section 7, "Proof of Lemma lemma:stiff_dissip" (sec:stiff), in the paper's order.

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "7. Proof of Lemma lemma:stiff_dissip"

#: the constants a bound on delta of eq:delta_cond may involve
_DELTA_SYMBOLS = ("mu_hat", "k", "m", "C_f", "n")

#: the constants eq:dotV's coefficients may involve
_DOTV_SYMBOLS = ("mu_hat", "m", "delta", "k", "C_f", "lambda_min")
#: what of (A6) the shape and barycentre equations take: equal masses and one friction law f (not the threshold)
_EQUAL_BLOCKS = ("masses", "friction")

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="eq:z_second_order", kind=Kind.EQUATION, section=SECTION, title="The second-order shape equation",
        printed=(r"\ddot z=\frac{1}{\bar{m}}\begin{pmatrix} f(t,\dot x_1)-f(t,\dot x_2)\\ \vdots\\ f(t,\dot x_{n-1})-"
                 r"f(t,\dot x_n)\end{pmatrix}-\frac{1}{\bar{m}}P P^\top\Ash (z-L(t))\eqqcolon\Psi(t,\dot x)-\B "
                 r"(z-L(t))"),
        uses=("eqcrawl", "hyp:stiffbody"),
        uses_only=(("hyp:stiffbody", _EQUAL_BLOCKS),),
        # row i: z_i'' = Psi_i - (B (z - L))_i with B = P P^T A_sh / m; B_term is (B (z - L))_i
        parts=(Part("Psi", "(f_i - f_next)/m", ("f_i", "f_next", "m", "n"), line=770),
               Part("B_term", "PPA_i/m", ("PPA_i", "m", "n"), line=784)),
    ),
    Statement(
        id="eq:delta_cond", kind=Kind.STATEMENT, section=SECTION, title="The bounds on delta make V positive definite",
        printed=(r"0<\delta<\min\left\{\frac{2\hat \mu k}{(2\bar{m}+C_f)},\frac{k}{2},\frac{k^2}{\bar{m}}(1-\cos"
                 r"\frac{\pi}{n})\right\},\quad \VV(z,\dot{z})= \frac{\norm{\dot{z}}^2}{2}+\frac{1}{2}\scal{\B z}{z}+"
                 r"\frac{\delta}{k} \scal{z}{\dot{z}}"),
        uses=("eq:z_second_order",),
        # the claim: every delta below the three bounds makes V positive definite (A_sh = k I) and
        # eq:dotV's first coefficient negative
        parts=(Part("bound1", "2*mu_hat*k/(2*m + C_f)", _DELTA_SYMBOLS, line=793),
               Part("bound2", "k/2", _DELTA_SYMBOLS, line=793),
               Part("bound3", "k**2/m*(1 - cos(pi/n))", _DELTA_SYMBOLS, line=793)),
    ),
    Statement(
        id="stmt:eig-PPT", kind=Kind.STATEMENT, section=SECTION, title="The eigenvalues of PP^T",
        printed=r"\text{the eigenvalues of } P P^\top \text{ are } 2-2\cos\frac{j\pi}{n-1},\ j=1,\dots,n-1",
        parts=(Part("eigenvalue", "2 - 2*cos(j*pi/(n - 1))", ("j", "n"), line=795,
                    corrected="2 - 2*cos(j*pi/n)"),),
    ),
    Statement(
        id="stmt:lambda-min-B", kind=Kind.STATEMENT, section=SECTION, title="The smallest eigenvalue of B",
        printed=(r"\lambda_\mathrm{min}(\B)\geq 2\frac{k}{\bar{m}}\left(1-\cos\frac{\pi}{n-1}\right)>0,\qquad \B\coloneqq"
                 r" \frac{1}{\bar{m}}P P^\top\Ash"),
        uses=("stmt:eig-PPT",),
        # the claim: lambda_min(B) >= lower_bound > 0 for every n >= 2, m > 0 and SPD A_sh with smallest eigenvalue k
        parts=(Part("lower_bound", "2*k/m*(1 - cos(pi/(n - 1)))", ("k", "m", "n"), line=795,
                    corrected="2*k/m*(1 - cos(pi/n))"),),
    ),
    Statement(
        id="eq:Vcoerc", kind=Kind.EQUATION, section=SECTION, title="V is coercive",
        printed=r"\lim_{\norm{(z,\theta)}\to+\infty}\VV(z,\theta)=+\infty",
        uses=("eq:delta_cond", "stmt:lambda-min-B"),
    ),
    Statement(
        id="eq:dotV", kind=Kind.EQUATION, section=SECTION, title="The derivative of V along orbits",
        printed=(r"\dot \VV(z,\dot z)\leq \left[-\frac{\hat \mu}{\bar{m}}+\frac{\delta}{k}\left(1+\frac{C_f}{2\bar{m}}"
                 r"\right)\right]\norm{\dot z}^2 +\frac{\delta}{k}\left(\frac{C_f}{2\bar{m}}-\lambda_\mathrm{min}\right)"
                 r"\norm{z}^2 +c_1(\norm{\dot z}+ \norm{z})"),
        uses=("eq:z_second_order", "hyp:A4", "hyp:stiffbody", "stmt:lambda-min-B"),
        # (A6)'s equal blocks and the Lipschitz constant C_f, which the bound keeps: the threshold is used after it
        uses_only=(("hyp:stiffbody", _EQUAL_BLOCKS + ("lipschitz",)),),
        # the coefficients of ||z'||^2 and ||z||^2 (the linear term c_1(||z'|| + ||z||) has no formula)
        parts=(Part("coef_dz", "-mu_hat/m + delta/k*(1 + C_f/(2*m))", _DOTV_SYMBOLS, line=820),
               Part("coef_z", "delta/k*(C_f/(2*m) - lambda_min)", _DOTV_SYMBOLS, line=820)),
    ),
    Statement(
        id="eq:Vsteep", kind=Kind.EQUATION, section=SECTION, title="V decreases steeply far away",
        printed=r"\lim_{\norm{(z,\theta)}\to+\infty}\dot \VV(z,\theta)=-\infty",
        uses=("eq:dotV", "hyp:stiffbody", "eq:delta_cond"),
    ),
    Statement(
        id="eq:1card_bis", kind=Kind.EQUATION, section=SECTION, title="The barycentre equation for equal blocks",
        printed=r"\dot u= -\frac{1}{n\bar{m}}\sum_{i=1}^n f(t,u+\dot\alpha_i)",
        uses=("eq:baric_decomp", "hyp:stiffbody"),
        uses_only=(("hyp:stiffbody", _EQUAL_BLOCKS),),
        parts=(Part("rhs", "-sum_f/(n*m)", ("sum_f", "n", "m"), line=839),),
    ),
    Statement(
        id="eq:baric_bound", kind=Kind.EQUATION, section=SECTION, title="The barycentre velocity enters a bounded set",
        printed=r"\abs{u(t)}=\abs{\dot{\bar{x}}(t)}\leq c_2+1 \qquad\text{for every $t\geq t_0$}",
        uses=("eq:baric_dissip", "stmt:stiff-beta"),
        # |u(t)| <= bound for t >= t0
        parts=(Part("bound", "c2 + 1", ("c2",), line=844),),
    ),
    Statement(
        id="eq:baric_dissip", kind=Kind.EQUATION, section=SECTION, title="The barycentre velocity decays",
        printed=r"\frac{\dd \abs{u(t)}}{\dd t}<-\frac{\hat \mu}{\bar{m}}\qquad\text{when $\abs{u(t)}\geq c_2+1$}",
        uses=("eq:1card_bis", "hyp:A3", "hyp:A4"),
        # d|u|/dt < rate when |u| >= threshold (with |alpha_i'| < c2)
        parts=(Part("rate", "-mu_hat/m", ("mu_hat", "m", "c2", "n"), line=849),
               Part("threshold", "c2 + 1", ("c2", "n"), line=849)),
    ),
    Statement(
        id="stmt:stiff-beta", kind=Kind.STATEMENT, section=SECTION, title="The time beta and t_0",
        printed=(r"\abs{u(t+\beta)}\leq c_2+1\ \text{where } \beta=\frac{\bar{m}(c_2+1-\abs{u(t)}) }{\hat\mu}>0;\quad "
                 r"t_0\coloneqq\tilde t_0+\frac{\bar{m} (c_2+1-\abs{u(\tilde t_0)}) }{\hat\mu}\ \text{if } "
                 r"\abs{u(\tilde t_0)}> c_2+1"),
        uses=("eq:baric_dissip",),
        # u stands for |u(t)| in beta and for |u(t~0)| in t0, where |u| > c2 + 1
        parts=(Part("beta", "m*(c2 + 1 - u)/mu_hat", ("m", "mu_hat", "c2", "u"), line=852,
                    corrected="m*(u - c2 - 1)/mu_hat"),
               Part("t0", "t0_tilde + m*(c2 + 1 - u)/mu_hat", ("t0_tilde", "m", "mu_hat", "c2", "u"), line=858,
                    corrected="t0_tilde + m*(u - c2 - 1)/mu_hat")),
    ),
)
