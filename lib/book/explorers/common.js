// Shared by the book's explorers (lib/book/explorers/): controls, SVG plots, number formatting.
// This is drawing and event code, not physics: every formula the explorers evaluate is in the
// generated module that lib/book/explorers/*.py puts in front of this file.

const SVG = "http://www.w3.org/2000/svg";

function node(tag, attributes = {}, children = []) {
  const element = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === "text") element.textContent = value;
    else if (key === "class") element.className = value;
    else element.setAttribute(key, value);
  }
  for (const child of children) element.append(child);
  return element;
}

function svgNode(tag, attributes = {}, parent = null) {
  const element = document.createElementNS(SVG, tag);
  for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, value);
  if (parent) parent.append(element);
  return element;
}

// A number as a person reads it: 3 significant digits, no "-0".
function format(x, digits = 3) {
  if (!Number.isFinite(x)) return String(x);
  if (Math.abs(x) < 1e-12) return "0";
  const text = Math.abs(x) >= 1e4 || Math.abs(x) < 1e-3
    ? x.toExponential(digits - 1) : x.toPrecision(digits);
  return text.includes("e") ? text : String(Number(text));
}

// The number of decimals a slider's step shows.
function decimals(step) {
  const text = String(step);
  return text.includes(".") ? text.split(".")[1].length : 0;
}

let nextId = 0;

// A labelled range input whose readout follows it while it is dragged ("input" events) and
// that the keyboard operates (arrows, Page Up/Down, Home/End: the browser's own range input).
// spec: {name, label, min, max, step, unit}.
function rangeControl(spec, value, onInput) {
  const id = `pmb-control-${++nextId}`;
  const input = node("input", {type: "range", id, min: spec.min, max: spec.max,
                               step: spec.step, name: spec.name});
  input.value = value;
  const readout = node("output", {for: id, class: "pmb-readout"});
  const label = node("label", {for: id, class: "pmb-name", text: spec.label});
  const show = () => {
    readout.textContent = Number(input.value).toFixed(decimals(spec.step)) +
      (spec.unit ? `\u2009${spec.unit}` : "");
  };
  show();
  input.addEventListener("input", () => { show(); onInput(Number(input.value)); });
  // JupyterLab's notebook takes arrow keys for itself; the slider keeps them.
  input.addEventListener("keydown", event => event.stopPropagation());
  const element = node("div", {class: "pmb-control"}, [label, input, readout]);
  return {element, input, set(v) { input.value = v; show(); }};
}

function checkControl(name, label, checked, onChange) {
  const id = `pmb-control-${++nextId}`;
  const input = node("input", {type: "checkbox", id, name});
  input.checked = checked;
  input.addEventListener("change", () => onChange(input.checked));
  input.addEventListener("keydown", event => event.stopPropagation());
  return {element: node("div", {class: "pmb-check"},
                        [input, node("label", {for: id, text: label})]), input};
}

function selectControl(name, label, options, value, onChange) {
  const id = `pmb-control-${++nextId}`;
  const select = node("select", {id, name},
                      options.map(option => node("option", {value: option, text: option})));
  select.value = value;
  select.addEventListener("change", () => onChange(select.value));
  select.addEventListener("keydown", event => event.stopPropagation());
  return {element: node("div", {class: "pmb-control pmb-select"},
                        [node("label", {for: id, class: "pmb-name", text: label}), select]),
          input: select};
}

function group(title, controls) {
  return node("fieldset", {class: "pmb-group"},
              [node("legend", {text: title}), ...controls.map(c => c.element)]);
}

// About n round tick values covering [lo, hi].
function ticks(lo, hi, n = 5) {
  const span = hi - lo;
  if (!(span > 0)) return [lo];
  const raw = span / n;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map(f => f * power).find(s => s >= raw) || 10 * power;
  const out = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
  }
  return out;
}

// An x–y plot in an SVG that scales with its container (viewBox): named polylines, a marker,
// axes that refit to the curves shown (fit()), linear or log10 y.
class Plot {
  constructor(parent, {xlabel, ylabel, logY = false, equal = false, title = ""}) {
    this.width = 360; this.height = 250;
    this.equal = equal;  // one metre the same length on both axes (paths in the plane)
    this.margin = {left: 58, right: 12, top: title ? 22 : 10, bottom: 40};
    this.logY = logY;
    this.svg = svgNode("svg", {viewBox: `0 0 ${this.width} ${this.height}`, class: "pmb-plot",
                               role: "img", "aria-label": title || ylabel}, parent);
    if (title) {
      svgNode("text", {x: this.width / 2, y: 14, "text-anchor": "middle",
                       class: "pmb-title"}, this.svg).textContent = title;
    }
    this.grid = svgNode("g", {class: "pmb-grid"}, this.svg);
    this.frame = svgNode("rect", {x: this.margin.left, y: this.margin.top,
      width: this.width - this.margin.left - this.margin.right,
      height: this.height - this.margin.top - this.margin.bottom, class: "pmb-frame"},
      this.svg);
    this.xlabel = svgNode("text", {x: (this.margin.left + this.width - this.margin.right) / 2,
      y: this.height - 6, "text-anchor": "middle", class: "pmb-axis-label"}, this.svg);
    this.xlabel.textContent = xlabel;
    const cy = (this.margin.top + this.height - this.margin.bottom) / 2;
    this.ylabel = svgNode("text", {x: 12, y: cy, "text-anchor": "middle",
      transform: `rotate(-90 12 ${cy})`, class: "pmb-axis-label"}, this.svg);
    this.ylabel.textContent = ylabel;
    this.curves = svgNode("g", {class: "pmb-curves"}, this.svg);
    this.series = new Map();
    this.marker = svgNode("circle", {r: 4.5, class: "pmb-marker", visibility: "hidden"},
                          this.svg);
    this.range = {x: [0, 1], y: [0, 1]};
  }

  // A named curve; style: {stroke, width, dash, opacity}.
  line(name, style) {
    const path = svgNode("polyline", {fill: "none", stroke: style.stroke,
      "stroke-width": style.width || 1.5, "stroke-dasharray": style.dash || "none",
      "stroke-opacity": style.opacity || 1, "stroke-linejoin": "round",
      "data-name": name}, this.curves);
    this.series.set(name, {path, xs: [], ys: [], visible: true});
    return path;
  }

  set(name, xs, ys) {
    const s = this.series.get(name);
    s.xs = xs; s.ys = this.logY ? ys.map(y => Math.log10(Math.max(Math.abs(y), 1e-17))) : ys;
  }

  show(name, visible) {
    const s = this.series.get(name);
    s.visible = visible;
    s.path.setAttribute("visibility", visible ? "visible" : "hidden");
  }

  // Refit both axes to the visible curves, then redraw them and the ticks.
  fit() {
    let xlo = Infinity, xhi = -Infinity, ylo = Infinity, yhi = -Infinity;
    for (const s of this.series.values()) {
      if (!s.visible) continue;
      for (let i = 0; i < s.xs.length; i++) {
        const x = s.xs[i], y = s.ys[i];
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        if (x < xlo) xlo = x; if (x > xhi) xhi = x;
        if (y < ylo) ylo = y; if (y > yhi) yhi = y;
      }
    }
    if (!(xhi >= xlo)) { xlo = 0; xhi = 1; }
    if (!(yhi >= ylo)) { ylo = 0; yhi = 1; }
    if (yhi - ylo < 1e-9 * Math.max(1, Math.abs(yhi))) {  // a flat curve: a band around it
      const pad = this.logY ? 1 : Math.max(Math.abs(yhi) * 0.1, 1e-3);
      ylo -= pad; yhi += pad;
    } else {
      const pad = 0.06 * (yhi - ylo);
      ylo -= pad; yhi += pad;
    }
    if (this.equal) {
      const w = this.width - this.margin.left - this.margin.right;
      const h = this.height - this.margin.top - this.margin.bottom;
      const scale = Math.max((xhi - xlo) / w, (yhi - ylo) / h);
      const xc = (xlo + xhi) / 2, yc = (ylo + yhi) / 2;
      [xlo, xhi] = [xc - scale * w / 2, xc + scale * w / 2];
      [ylo, yhi] = [yc - scale * h / 2, yc + scale * h / 2];
    }
    this.range = {x: [xlo, xhi === xlo ? xlo + 1 : xhi], y: [ylo, yhi]};
    this.drawTicks();
    for (const s of this.series.values()) {
      const points = [];
      for (let i = 0; i < s.xs.length; i++) {
        if (Number.isFinite(s.ys[i])) {
          points.push(`${this.px(s.xs[i]).toFixed(2)},${this.py(s.ys[i]).toFixed(2)}`);
        }
      }
      s.path.setAttribute("points", points.join(" "));
    }
  }

  px(x) {
    const [lo, hi] = this.range.x;
    return this.margin.left + (x - lo) / (hi - lo) *
      (this.width - this.margin.left - this.margin.right);
  }

  py(y) {
    const [lo, hi] = this.range.y;
    return this.height - this.margin.bottom - (y - lo) / (hi - lo) *
      (this.height - this.margin.top - this.margin.bottom);
  }

  drawTicks() {
    this.grid.replaceChildren();
    const [xlo, xhi] = this.range.x, [ylo, yhi] = this.range.y;
    const bottom = this.height - this.margin.bottom, right = this.width - this.margin.right;
    for (const x of ticks(xlo, xhi, 5)) {
      const X = this.px(x);
      svgNode("line", {x1: X, x2: X, y1: this.margin.top, y2: bottom}, this.grid);
      svgNode("text", {x: X, y: bottom + 14, "text-anchor": "middle"}, this.grid)
        .textContent = format(x);
    }
    const yTicks = this.logY ? ticks(ylo, yhi, 4).filter(v => Number.isInteger(Math.round(v)))
      .map(Math.round).filter((v, i, a) => a.indexOf(v) === i) : ticks(ylo, yhi, 5);
    for (const y of yTicks) {
      if (y < ylo || y > yhi) continue;
      const Y = this.py(y);
      svgNode("line", {x1: this.margin.left, x2: right, y1: Y, y2: Y}, this.grid);
      svgNode("text", {x: this.margin.left - 4, y: Y + 3.5, "text-anchor": "end"}, this.grid)
        .textContent = this.logY ? `1e${y}` : format(y);
    }
  }

  mark(x, y) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) {
      this.marker.setAttribute("visibility", "hidden");
      return;
    }
    this.marker.setAttribute("cx", this.px(x));
    this.marker.setAttribute("cy", this.py(this.logY ? Math.log10(Math.abs(y)) : y));
    this.marker.setAttribute("visibility", "visible");
  }
}

// A legend as HTML under a plot: it wraps on a narrow screen instead of covering the curves.
function legend(entries) {
  return node("div", {class: "pmb-legend"}, entries.map(([text, style]) => {
    const swatch = node("span", {class: "pmb-swatch"});
    swatch.style.borderTop = `${style.width || 2}px ${style.dash ? "dashed" : "solid"} ` +
      style.stroke;
    swatch.style.opacity = style.opacity || 1;
    return node("span", {class: "pmb-legend-entry", "data-name": text}, [swatch, text]);
  }));
}
