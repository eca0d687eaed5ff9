// helixswim book: a saved widget has no kernel behind it. Controls that only a
// live kernel can serve (class "hs-live-only", set by the library, e.g. the
// explorer's "Animate this stroke" button) are disabled on the static page and
// say why; in JupyterLab (`make lab`) this script is not loaded and they work.
// It also typesets the mathematics of saved widget outputs, which the widget
// manager renders after MathJax has typeset the page
// (window.helixswimTypesetPending: the promise of the last typesetting).
(function () {
  "use strict";
  var NOTE = "needs a live Python kernel: run `make lab`";
  function disable(root) {
    var els = (root || document).querySelectorAll(".hs-live-only");
    for (var i = 0; i < els.length; i++) {
      var el = els[i];
      var b = el.tagName === "BUTTON" ? el : el.querySelector("button");
      if (!b || b.disabled) { continue; }
      b.disabled = true;
      b.title = NOTE;
      b.setAttribute("aria-disabled", "true");
      if (b.textContent.indexOf("live kernel") < 0) {
        b.textContent = b.textContent + " (needs a live kernel)";
      }
    }
  }
  window.helixswimDisableLiveOnly = disable;

  // Saved widget outputs are rendered after MathJax typeset the page: typeset them too.
  var pending = Promise.resolve();
  window.helixswimTypesetPending = pending;
  function typeset(nodes) {
    var mj = window.MathJax;
    if (!nodes.length || !(mj && mj.typesetPromise && mj.startup && mj.startup.promise)) { return; }
    pending = pending.then(function () { return mj.startup.promise; })
      .then(function () { return mj.typesetPromise(nodes); })
      .catch(function (e) { console.warn("helixswim: typesetting a widget output failed", e); });
    window.helixswimTypesetPending = pending;
  }
  function untypeset(records) {
    var out = [];
    records.forEach(function (r) {
      r.addedNodes.forEach(function (n) {
        if (n.nodeType === 1 && n.closest(".jupyter-widgets, .widget-output, .jp-OutputArea") &&
            !n.closest("mjx-container") && n.textContent.indexOf("\\(") >= 0) { out.push(n); }
      });
    });
    return out;
  }
  function start() {
    disable();
    new MutationObserver(function (records) {
      disable();
      typeset(untypeset(records));
    }).observe(document.body, { childList: true, subtree: true });
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
})();
