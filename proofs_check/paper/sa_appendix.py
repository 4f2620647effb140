"""The claims of Appendix A, "Proof of Theorem th:glob_existence" (sec:globalexistence).

As data: ids, kinds, the statements as printed, what each uses.
"""

from proofs_check.paper.statement import Part, Statement
from proofs_check.results import Kind

SECTION = "A. Proof of Theorem th:glob_existence"

STATEMENTS: tuple[Statement, ...] = (
    Statement(
        id="stmt:app-energy-identity", kind=Kind.STATEMENT, section=SECTION, title="The energy identity",
        printed=(r"\frac{1}{2}\norm{\dot x(t)}^2_{\mathbb{M}}+\frac{1}{2}\langle\A x(t), x(t)\rangle +\int_{t_0}^t "
                 r"\langle F(s,\dot x(s)), \dot x(s)\rangle\dd s=C_0+\int_{t_0}^t \langle\ell(s), \dot x(s)\rangle\dd s"),
        uses=("eqcrawl", "eq:Aenergy"),
        # energy(t) + int_t0^t dissipation ds = C_0 + int_t0^t supply ds, with ||x'||_M^2 = <M x', x'> (the
        # square-root norm of stmt:norm-M) and C_0 the energy at t_0
        parts=(Part("energy", "qM/2 + qA/2", ("qM", "qA", "n"), line=879),
               Part("dissipation", "Fv", ("Fv", "lv", "n"), line=879),
               Part("supply", "lv", ("Fv", "lv", "n"), line=879)),
    ),
    Statement(
        id="stmt:app-gronwall", kind=Kind.STATEMENT, section=SECTION, title="The Young and Gronwall steps",
        printed=(r"\frac{1}{2}\norm{\dot x(t)}^2_{\mathbb{M}}\leq C_0+\frac{\widehat{C}}{2} (t-t_0)+\widehat{C}"
                 r"\int_{t_0}^t \frac{1}{2}\norm{\dot x(s)}^2_{\mathbb{M}}\dd s,\quad \frac{1}{2}\norm{\dot x(t)}^2_{"
                 r"\mathbb{M}}\leq \alpha(\omega) e^{\widehat{C}(t-t_0)}\leq \alpha(\omega)e^{\widehat{C}(\omega-t_0)}"),
        uses=("stmt:app-energy-identity", "hyp:Dfric"),
        # the uniform bound of 1/2||x'(t)||_M^2 for every t in J = [t_0, t_0 + omega) (line 876): printed
        # alpha(omega) e^{C^(omega - t_0)}, alpha(t) = C_0 + C^(t - t_0)/2
        parts=(Part("uniform_bound", "(C0 + Chat*(omega - t0)/2)*exp(Chat*(omega - t0))", ("C0", "Chat", "omega", "t0"),
                    line=892, corrected="(C0 + Chat*omega/2)*exp(Chat*omega)"),),
    ),
)
