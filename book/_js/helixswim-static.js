// helixswim book: a saved widget has no kernel behind it. Controls that only a
// live kernel can serve (class "hs-live-only", set by the library, e.g. the
// explorer's "Animate this stroke" button) are disabled on the static page and
// say why; in JupyterLab (`make lab`) this script is not loaded and they work.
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
  function start() {
    disable();
    new MutationObserver(function () { disable(); }).observe(document.body, { childList: true, subtree: true });
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
})();
