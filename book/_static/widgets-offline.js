// Loaded on pages with widgets, after require.js and before the widget manager (the order of
// nb_ipywidgets_js in _config.yml). It lets @jupyter-widgets/html-manager 1.0.x work offline
// with the book's MathJax 3; see lib/book/sphinx_extension.py for why each part is needed.
(function () {
  // Module names -> the widget manager served by this book, so its fonts resolve there too.
  var root = document.documentElement.dataset.content_root || "./";
  var dist = root + "_static/html-manager/dist";
  // anywidget, the explorers' front end (lib/book/explorers/): the served copy, not a CDN.
  require.config({paths: {"@jupyter-widgets": dist, "@jupyter-widgets/html-manager/dist": dist,
                          "anywidget": root + "_static/anywidget/dist/index"}});

  // MathJax 2's Hub.Queue(["Typeset", Hub, element]) for the widget manager, on MathJax 3.
  function hub() {
    return {Queue: function () {
      for (var i = 0; i < arguments.length; i++) {
        var job = arguments[i];
        if (Array.isArray(job) && job[0] === "Typeset" && window.MathJax.typesetPromise) {
          window.MathJax.typesetPromise(job[2] ? [job[2]] : undefined);
        }
      }
    }};
  }
  // Before MathJax 3 loads, window.MathJax is its configuration; MathJax then replaces the
  // object, so the Hub is added again once it is ready.
  var config = window.MathJax = window.MathJax || {};
  config.Hub = hub();
  config.startup = config.startup || {};
  var ready = config.startup.ready;
  config.startup.ready = function () {
    if (ready) { ready(); } else { window.MathJax.startup.defaultReady(); }
    window.MathJax.Hub = hub();
  };
})();
