/* reports/blueprint.html: the interactivity on dot's SVG (verify/render/blueprint.py inlines this file).
 * The claims' data is the JSON of #blueprint-data; each claim's node is the SVG group whose id is the
 * claim's key. Clicking a node (or Enter on it) shows the claim in #panel; the checkbox
 * #findings-filter hides every claim that is neither a finding nor rests on one. Nothing is fetched. */
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("blueprint-data").textContent);
  var byId = {};
  data.claims.forEach(function (c) { byId[c.id] = c; });
  var svg = document.querySelector("#graph svg");
  var panel = document.getElementById("panel");

  function el(tag, attrs, children) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    (children || []).forEach(function (c) { e.appendChild(typeof c === "string" ? document.createTextNode(c) : c); });
    return e;
  }

  /* A statement's pieces: text as text, math typeset by KaTeX (its source shown if KaTeX cannot). */
  function typeset(pieces, cls) {
    var box = el("div", {"class": "statement " + cls});
    pieces.forEach(function (p) {
      if (p[0] === "text") { box.appendChild(document.createTextNode(p[1])); return; }
      var span = el(p[0] === "display" ? "div" : "span", {"class": "math"});
      try {
        katex.render(p[1], span, {displayMode: p[0] === "display", throwOnError: false, strict: "ignore",
                                  output: "htmlAndMathml"});
      } catch (err) {
        span.textContent = p[1];
      }
      box.appendChild(span);
    });
    return box;
  }

  function source(text) {
    return el("details", {"class": "source"}, [el("summary", {}, ["LaTeX source"]), el("pre", {}, [text])]);
  }

  function link(id) {
    var a = el("a", {"class": "claim-link", href: "#" + byId[id].key, "data-claim": id}, [id]);
    a.addEventListener("click", function (ev) { ev.preventDefault(); select(id, true); });
    return a;
  }

  function links(ids, none) {
    if (!ids.length) return el("p", {"class": "none"}, [none]);
    return el("ul", {}, ids.map(function (id) { return el("li", {}, [link(id)]); }));
  }

  function place(c) {
    var where = c.line ? "paper.tex line " + c.line : "no line of its own in paper.tex";
    return c.number ? where + ", " + c.number : where;
  }

  function show(c) {
    panel.textContent = "";
    var verdict = el("p", {"class": "verdict-line"}, [el("span", {"class": "verdict status-" + c.status}, [c.status]),
      c.strength ? " (" + c.strength + ")" : "", ", scope: " + c.scope]);
    panel.appendChild(el("h2", {}, [el("span", {"class": "claim-id"}, [c.id]), ": " + c.title]));
    panel.appendChild(el("p", {"class": "place"}, [c.kind + "; " + place(c) + "; section " + c.section]));
    panel.appendChild(el("h3", {}, ["Verdict"]));
    panel.appendChild(verdict);
    if (c.statement !== "paper") panel.appendChild(el("p", {}, ["judged: the statement of " + c.statement]));
    if (c.reason) panel.appendChild(el("p", {"class": "reason"}, [c.reason]));
    if (c.undecided.length) panel.appendChild(el("p", {}, ["undecided checks: " + c.undecided.join(", ")]));
    if (c.conditional_on.length) {
      panel.appendChild(el("h3", {}, ["Conditional on"]));
      panel.appendChild(links(c.conditional_on, ""));
    }
    panel.appendChild(el("h3", {}, ["Printed statement"]));
    panel.appendChild(c.printed.length ? typeset(c.printed, "printed") : el("p", {}, ["(none recorded)"]));
    if (c.printed_source) panel.appendChild(source(c.printed_source));
    if (c.corrected_source) {
      panel.appendChild(el("h3", {}, ["Corrected statement"]));
      panel.appendChild(typeset(c.corrected, "corrected"));
      var src = source(c.corrected_source);
      src.setAttribute("class", "source corrected-source");
      panel.appendChild(src);
    }
    panel.appendChild(el("h3", {}, ["Evidence"]));
    if (!c.checks.length) panel.appendChild(el("p", {}, ["no check implemented"]));
    c.checks.forEach(function (k) {
      var box = el("div", {"class": "check"}, [
        el("div", {}, [el("span", {"class": "check-name"}, [k.name]), " (" + k.method + "): ",
          el("span", {"class": "verdict status-" + k.status}, [k.status]), k.strength ? " (" + k.strength + ")" : ""]),
        el("div", {}, ["scope: " + k.scope]), el("div", {"class": "evidence"}, [k.evidence])]);
      if (k.tolerance) box.appendChild(el("div", {}, ["tolerance: " + k.tolerance]));
      if (k.consequences) box.appendChild(el("div", {}, ["consequences: " + k.consequences]));
      panel.appendChild(box);
    });
    panel.appendChild(el("h3", {}, ["Uses"]));
    panel.appendChild(links(c.uses, "nothing of the paper's"));
    panel.appendChild(el("h3", {}, ["Used by"]));
    panel.appendChild(links(c.used_by, "no claim of the paper"));
  }

  function node(c) { return document.getElementById(c.key); }

  function select(id, scroll) {
    var c = byId[id];
    svg.querySelectorAll(".selected, .related").forEach(function (g) { g.classList.remove("selected", "related"); });
    svg.classList.add("has-selection");
    node(c).classList.add("selected");
    c.uses.concat(c.used_by).forEach(function (u) { node(byId[u]).classList.add("related"); });
    data.edges.forEach(function (e) {
      if (e.used === id || e.user === id) document.getElementById(e.key).classList.add("related");
    });
    show(c);
    panel.scrollTop = 0;
    if (scroll) node(c).scrollIntoView({block: "center", inline: "center"});
  }

  data.claims.forEach(function (c) {
    var g = node(c);
    if (!g) { console.error("blueprint: no node for " + c.id); return; }
    g.setAttribute("tabindex", "0");
    g.setAttribute("role", "button");
    g.setAttribute("aria-label", c.id + ": " + c.status);
    g.setAttribute("data-claim", c.id);
    g.addEventListener("click", function () { select(c.id, false); });
    g.addEventListener("keydown", function (ev) {
      if (ev.key === "Enter" || ev.key === " ") { ev.preventDefault(); select(c.id, false); }
    });
  });

  /* The findings and what rests on them; every other claim and every edge touching one is hidden. */
  document.getElementById("findings-filter").addEventListener("change", function (ev) {
    var only = ev.target.checked;
    data.claims.forEach(function (c) { node(c).classList.toggle("bp-filtered", only && !c.affected); });
    data.edges.forEach(function (e) {
      var keep = byId[e.used].affected && byId[e.user].affected;
      document.getElementById(e.key).classList.toggle("bp-filtered", only && !keep);
    });
  });

  /* Zoom: the SVG's own size times a factor; "fit" sets it to the width of the graph pane. */
  var width = parseFloat(svg.getAttribute("width")), height = parseFloat(svg.getAttribute("height"));
  var factor = 1;
  function zoom(f) {
    factor = Math.min(4, Math.max(0.1, f));
    svg.setAttribute("width", (width * factor).toFixed(1) + "pt");
    svg.setAttribute("height", (height * factor).toFixed(1) + "pt");
  }
  document.getElementById("zoom-in").addEventListener("click", function () { zoom(factor * 1.25); });
  document.getElementById("zoom-out").addEventListener("click", function () { zoom(factor / 1.25); });
  function fit() {
    var pane = document.getElementById("graph").clientWidth - 16;
    if (pane > 0) zoom(pane / (width * 4 / 3));
  }
  document.getElementById("zoom-fit").addEventListener("click", fit);

  var start = location.hash.slice(1);
  var first = data.claims.filter(function (c) { return c.key === start; })[0];
  if (first) select(first.id, true); else fit();  /* the whole graph first, unless a claim is asked for */
}());
