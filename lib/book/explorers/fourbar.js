// The four-bar explorer (lib/book/explorers/fourbar.py): drawing and controls. Everything it
// computes comes from the generated functions in front of this file: grashof, crankState and
// inverseDynamics (lib/book/javascript.py, printed from lib.fourbar's sympy results).

const SAMPLES = 721;  // crank angles per revolution, θ_k = 2πk/720: 0, π/2, π, … are among them
const PINS = ["O", "A", "B", "C"];
const COLOURS = {tau: "#1f77b4", O: "#ff7f0e", A: "#2ca02c", B: "#d62728", C: "#9467bd",
                 crank: "#1f77b4", coupler: "#2ca02c", rocker: "#d62728"};
// PARAMETERS (the order the generated functions take them), CONTROLS, THETA, BRANCHES and
// SIGMA are generated from Python (lib/book/explorers/fourbar.py).

// The pins and the centres of mass at a closed crank state, from the generated positions():
// {O, A, B, C, G: [G1, G2, G3]}. O and C are the ground pivots (0, 0) and (g, 0).
function linkagePoints(p, state) {
  const [Ax, Ay, Bx, By, G1x, G1y, G2x, G2y, G3x, G3y] = positions(state.unit, p);
  return {O: [0, 0], A: [Ax, Ay], B: [Bx, By], C: [p[3], 0],
          G: [[G1x, G1y], [G2x, G2y], [G3x, G3y]]};
}

function rangeText(ranges) {
  return ranges.map(([lo, hi]) => `[${format(lo, 4)}, ${format(hi, 4)}]`).join(" ∪ ") + " rad";
}

function render({model, el}) {
  const root = node("div", {class: "pmb-explorer pmb-fourbar"});
  el.append(root);
  const controls = {};
  const changed = (name, value) => { model.set(name, value); model.save_changes(); };
  const branch = selectControl("branch", "branch", BRANCHES, model.get("branch"),
                               v => changed("branch", v));
  const groups = CONTROLS.map(({title, controls: specs}) => group(title, specs.map(s => {
    controls[s.name] = rangeControl(s, model.get(s.name), v => changed(s.name, v));
    return controls[s.name];
  }).concat(specs.some(s => s.name === "omega") ? [branch] : [])));
  const controlBox = node("div", {class: "pmb-controls"}, groups);
  const pins = PINS.map(pin => checkControl(`F_${pin}`, `|F_${pin}|`,
    model.get("forces").includes(pin),
    () => changed("forces", PINS.filter((q, k) => pins[k].input.checked))));

  const play = node("button", {type: "button", class: "pmb-play", text: "▶ Play"});
  const theta = rangeControl(THETA, model.get("theta"), v => setTheta(v, true));
  const label = node("p", {class: "pmb-status", "aria-live": "polite"});
  const message = node("p", {class: "pmb-message", role: "status"});
  const figures = node("div", {class: "pmb-figures"});
  const drawingPanel = node("div", {class: "pmb-panel"});
  const plotPanel = node("div", {class: "pmb-panel"});
  figures.append(drawingPanel, plotPanel);
  // the figure first (on a phone the controls follow it), then the crank angle, then the rest
  root.append(label, message, figures,
              node("div", {class: "pmb-time"}, [play, theta.element]), controlBox);

  // the linkage, in world coordinates (y up: drawn at −y)
  const drawing = svgNode("svg", {class: "pmb-linkage", role: "img",
    "aria-label": "the linkage at the current crank angle", preserveAspectRatio: "xMidYMid meet"},
    drawingPanel);
  const pathLine = svgNode("polyline", {class: "pmb-coupler-path", fill: "none"}, drawing);
  const ground = svgNode("g", {class: "pmb-ground"}, drawing);
  const links = {};
  for (const name of ["crank", "coupler", "rocker"]) {
    links[name] = svgNode("line", {class: `pmb-link pmb-${name}`, stroke: COLOURS[name]},
                          drawing);
  }
  const centres = ["crank", "coupler", "rocker"].map(name =>
    svgNode("circle", {class: "pmb-com", stroke: COLOURS[name]}, drawing));
  const pinDots = PINS.map(() => svgNode("circle", {class: "pmb-pin"}, drawing));
  const pinLabels = PINS.map(pin => {
    const t = svgNode("text", {class: "pmb-pin-label"}, drawing);
    t.textContent = pin;
    return t;
  });
  drawingPanel.append(node("p", {class: "pmb-caption",
    text: "Crank OA, coupler AB, rocker CB; ○ centres of mass; dashed: the path of the " +
          "coupler's centre of mass."}));

  const plot = new Plot(plotPanel, {xlabel: "t (s)", ylabel: "τ (N·m)"});
  plot.line("tau", {stroke: COLOURS.tau, width: 2});
  for (const pin of PINS) plot.line(pin, {stroke: COLOURS[pin], width: 1.2});
  const legendBox = node("div");
  plotPanel.append(legendBox);

  let current = null;   // one revolution of the current linkage, or null
  let playing = false, last = null;
  const params = () => PARAMETERS.map(n => model.get(n));

  function refuse(text) {
    current = null;
    message.textContent = text;
    message.hidden = false;
    figures.hidden = true;
    theta.element.hidden = play.hidden = true;
    stop();
  }

  function recompute() {
    const p = params();
    const omega = model.get("omega"), sigma = SIGMA[model.get("branch")];
    const kind = grashof(p);
    const first = kind.ranges[0];
    if (!first || !crankState(p, (first[0] + first[1]) / 2, sigma).closes) {
      label.textContent = "";
      refuse("This linkage cannot be assembled at any crank angle: one link is longer " +
             "than the other three together.");
      return;
    }
    label.textContent = `${kind.label}; assembles ` + (kind.fullRevolution
      ? "at every crank angle (a full revolution)" : `only for θ in ${rangeText(kind.ranges)}`);
    if (!kind.fullRevolution) {
      refuse("This linkage cannot turn a full crank revolution: it closes only for θ in " +
             `${rangeText(kind.ranges)}.`);
      return;
    }
    const thetas = [], times = [], rows = [], points = [];
    for (let k = 0; k < SAMPLES; k++) {
      const th = 2 * Math.PI * k / (SAMPLES - 1);
      const state = crankState(p, th, sigma);
      const row = state.closes && !state.deadPoint ? inverseDynamics(p, th, omega, 0, sigma) : null;
      if (row === null) {
        refuse(`A dead point at θ = ${format(th, 4)} rad: the coupler and the rocker line up ` +
               "(transmission angle 0 or π), and there the crank cannot drive this linkage. Try the " +
               "other branch or other lengths.");
        return;
      }
      thetas.push(th); times.push(th / omega); rows.push(row);
      points.push(linkagePoints(p, state));
    }
    const column = name => rows.map(r => r[OUTPUTS.indexOf(name)]);
    const tau = column("tau");
    const start = OUTPUTS.indexOf("F_Ox");
    const pinForces = rows.map(r => pin_force_magnitudes(r.slice(start, start + 8)));
    const magnitudes = {};
    PINS.forEach((pin, k) => { magnitudes[pin] = pinForces.map(m => m[k]); });
    // the drawing's extent over the whole revolution, so that it stays put while it turns
    let xlo = Math.min(0, p[3]), xhi = Math.max(0, p[3]), ylo = 0, yhi = 0;
    for (const q of points) {
      for (const [x, y] of [q.A, q.B]) {
        xlo = Math.min(xlo, x); xhi = Math.max(xhi, x);
        ylo = Math.min(ylo, y); yhi = Math.max(yhi, y);
      }
    }
    const size = Math.max(xhi - xlo, yhi - ylo), pad = 0.08 * size;
    drawing.setAttribute("viewBox", `${xlo - pad} ${-yhi - pad} ${xhi - xlo + 2 * pad} ` +
                         `${yhi - ylo + 2 * pad + 0.06 * size}`);
    const r = 0.018 * size;
    drawing.style.setProperty("--pmb-unit", `${r}px`);
    pathLine.setAttribute("points", points.map(q => `${q.G[1][0]},${-q.G[1][1]}`).join(" "));
    ground.replaceChildren();
    for (const x of [0, p[3]]) {
      svgNode("path", {d: `M ${x} 0 L ${x - 2.2 * r} ${3.2 * r} L ${x + 2.2 * r} ${3.2 * r} Z`},
              ground);
    }
    for (const c of centres) c.setAttribute("r", 1.3 * r);
    for (const d of pinDots) d.setAttribute("r", r);
    for (const t of pinLabels) t.setAttribute("font-size", 4 * r);
    current = {p, omega, sigma, thetas, times, tau, magnitudes, rows, label: kind.label};
    message.hidden = true;
    figures.hidden = false;
    theta.element.hidden = play.hidden = false;
    plot.set("tau", times, tau);
    for (const pin of PINS) plot.set(pin, times, magnitudes[pin]);
    showForces();
    drawFrame();
  }

  function showForces() {
    const shown = model.get("forces");
    for (const pin of PINS) plot.show(pin, shown.includes(pin));
    plot.ylabel.textContent = shown.length ? "τ (N·m), |F| (N)" : "τ (N·m)";
    legendBox.replaceChildren(legend([["τ", {stroke: COLOURS.tau, width: 2}],
      ...shown.map(pin => [`|F_${pin}|`, {stroke: COLOURS[pin], width: 1.2}])]));
    plot.fit();
    drawFrame();
  }

  function drawFrame() {
    if (!current) return;
    const {p, omega, sigma} = current;
    const th = model.get("theta");
    const state = crankState(p, th, sigma);
    if (!state.closes || state.deadPoint) return;  // only between samples that all close
    const row = inverseDynamics(p, th, omega, 0, sigma);
    const q = linkagePoints(p, state);
    const segments = {crank: [q.O, q.A], coupler: [q.A, q.B], rocker: [q.C, q.B]};
    Object.entries(segments).forEach(([name, [u, v]], k) => {
      const line = links[name];
      line.setAttribute("x1", u[0]); line.setAttribute("y1", -u[1]);
      line.setAttribute("x2", v[0]); line.setAttribute("y2", -v[1]);
      centres[k].setAttribute("cx", q.G[k][0]);
      centres[k].setAttribute("cy", -q.G[k][1]);
    });
    PINS.forEach((pin, k) => {
      const [x, y] = q[pin];
      pinDots[k].setAttribute("cx", x); pinDots[k].setAttribute("cy", -y);
      pinLabels[k].setAttribute("x", x + 1.5 * Number(pinDots[k].getAttribute("r")));
      pinLabels[k].setAttribute("y", -y - 1.5 * Number(pinDots[k].getAttribute("r")));
    });
    const period = 2 * Math.PI / omega;
    plot.mark((((th % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI)) / omega % period, row[0]);
    current.frame = {theta: th, tau: row[0]};
  }

  // The change event (below) moves the slider and draws the frame.
  function setTheta(value, save) {
    model.set("theta", value);
    if (save) model.save_changes();
  }

  // Play: θ advances at ω rad/s of real time, one step per display frame.
  function step(now) {
    if (!playing) return;
    if (last !== null && current) {
      const dt = Math.min((now - last) / 1000, 0.1);
      setTheta((model.get("theta") + current.omega * dt) % (2 * Math.PI), false);
    }
    last = now;
    requestAnimationFrame(step);
  }
  function stop() {
    if (!playing) return;
    playing = false;
    play.textContent = "▶ Play";
    play.setAttribute("aria-pressed", "false");
    model.save_changes();
  }
  play.addEventListener("click", () => {
    if (playing) { stop(); return; }
    playing = true; last = null;
    play.textContent = "⏸ Pause";
    play.setAttribute("aria-pressed", "true");
    requestAnimationFrame(step);
  });

  // changes from Python (or from another view of the same widget)
  for (const name of PARAMETERS.concat(["omega"])) {
    model.on(`change:${name}`, () => { controls[name].set(model.get(name)); recompute(); });
  }
  model.on("change:branch", () => { branch.input.value = model.get("branch"); recompute(); });
  model.on("change:forces", () => {
    PINS.forEach((pin, k) => { pins[k].input.checked = model.get("forces").includes(pin); });
    showForces();
  });
  model.on("change:theta", () => { theta.set(model.get("theta")); drawFrame(); });

  // the pin-force check boxes sit under the plot, where they act
  plotPanel.append(node("div", {class: "pmb-checks"}, pins.map(c => c.element)));
  recompute();

  // for the book's tests and bench: the generated physics and what is on the screen
  el.pmbExplorer = {
    physics: {grashof, crankState, inverseDynamics, OUTPUTS},
    shown: () => current && {params: current.p, omega: current.omega, sigma: current.sigma,
                             thetas: current.thetas, tau: current.tau, label: current.label,
                             magnitudes: current.magnitudes, frame: current.frame},
    message: () => (message.hidden ? "" : message.textContent),
    label: () => label.textContent,
  };
  return () => { playing = false; };
}

export default {render};
