// Exercise 1's explorer (lib/book/explorers/exercise1.py): integration, drawing and controls.
// The accelerations, the coordinate map and the rod's stretch are the generated functions in
// front of this file (lib/book/javascript.py, printed from lib.exercise1's sympy results);
// the integrator is the classical fixed-step RK4 of lib/simulate.py.
// CONTROLS and FORMULATIONS are generated from Python (lib/book/explorers/exercise1.py).

const PARAMS = ["m1", "m2", "h", "g"];
const STYLES = {
  approach1: {width: 5, opacity: 0.35},
  approach2: {width: 2.5, dash: "6 4"},
  newton_euler: {width: 1},
};
const PARTICLE_COLOURS = ["#1f77b4", "#d62728"];

// y' = f(y) by RK4 with step dt from 0 to steps·dt: the states at every step, y0 first.
function rk4(f, y0, dt, steps) {
  const ys = [y0];
  let y = y0;
  const add = (u, v, s) => u.map((x, i) => x + s * v[i]);
  for (let k = 0; k < steps; k++) {
    const k1 = f(y), k2 = f(add(y, k1, dt / 2)), k3 = f(add(y, k2, dt / 2)), k4 = f(add(y, k3, dt));
    y = y.map((x, i) => x + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]));
    ys.push(y);
  }
  return ys;
}

const ACCELERATIONS = {approach1, approach2, newton_euler};

// One formulation in the generalized coordinates (x1, y1, θ): states (x1, y1, θ, rates).
function generalizedRun(name, p, y0, forces, dt, steps) {
  const accelerations = ACCELERATIONS[name];
  return rk4(y => [y[3], y[4], y[5], ...accelerations(p, y, forces).slice(0, 3)],
             y0, dt, steps);
}

// Approach 2 as it stands, in (x1, y1, x2, y2) and rates, with Baumgarte's gains (α, β).
function cartesianRun(p, y0, forces, gains, dt, steps) {
  return rk4(y => [y[4], y[5], y[6], y[7], ...approach2_cartesian(p, y, forces, gains)
    .slice(0, 4)], cartesian_state(p, y0), dt, steps);
}

function render({model, el}) {
  const root = node("div", {class: "pmb-explorer pmb-exercise1"});
  el.append(root);
  const controls = {};
  const groups = CONTROLS.map(({title, controls: specs}) => group(title, specs.map(s => {
    controls[s.name] = rangeControl(s, model.get(s.name), v => {
      model.set(s.name, v); model.save_changes();  // the change event below recomputes
    });
    return controls[s.name];
  })));
  const summary = node("p", {class: "pmb-summary", "aria-live": "polite"});
  const figures = node("div", {class: "pmb-figures"});
  const pathPanel = node("div", {class: "pmb-panel"});
  const driftPanel = node("div", {class: "pmb-panel"});
  figures.append(pathPanel, driftPanel);
  root.append(figures, summary, node("div", {class: "pmb-controls"}, groups));

  const paths = new Plot(pathPanel, {xlabel: "x (m)", ylabel: "y (m)", equal: true,
                                     title: "the two particles' paths"});
  for (const name of FORMULATIONS.map(f => f.name)) {
    PARTICLE_COLOURS.forEach((stroke, k) => paths.line(`${name}-${k + 1}`,
                                                       {...STYLES[name], stroke}));
  }
  paths.line("rod", {stroke: "#222", width: 2.5});
  pathPanel.append(legend([
    ...FORMULATIONS.map(f => [f.label, {...STYLES[f.name], stroke: "#555"}]),
    ["particle 1", {stroke: PARTICLE_COLOURS[0], width: 2}],
    ["particle 2", {stroke: PARTICLE_COLOURS[1], width: 2}],
    ["the rod at the end", {stroke: "#222", width: 2.5}]]));

  const drift = new Plot(driftPanel, {xlabel: "t (s)", ylabel: "| |q₁ − q₂| − h | (m)",
                                      logY: true, title: "Approach 2 in x₁, y₁, x₂, y₂"});
  const DRIFT = {plain: {stroke: "#d62728", width: 1.8},
                 baumgarte: {stroke: "#2ca02c", width: 1.8}};
  drift.line("plain", DRIFT.plain);
  drift.line("baumgarte", DRIFT.baumgarte);
  const driftLegend = node("div");
  driftPanel.append(driftLegend);

  let last = null;
  function recompute() {
    const get = name => model.get(name);
    const p = PARAMS.map(get);
    const y0 = [0, 0, get("theta"), get("x1_dot"), get("y1_dot"), get("theta_dot")];
    const forces = ["f1x", "f1y", "f2x", "f2y"].map(get);
    const dt = get("dt"), steps = Math.max(1, Math.round(get("t_end") / dt));
    const times = Array.from({length: steps + 1}, (_, k) => k * dt);
    const runs = {};
    for (const {name} of FORMULATIONS) {
      runs[name] = generalizedRun(name, p, y0, forces, dt, steps);
      const cartesian = runs[name].map(y => cartesian_state(p, y));
      for (const k of [0, 1]) {
        paths.set(`${name}-${k + 1}`, cartesian.map(q => q[2 * k]),
                  cartesian.map(q => q[2 * k + 1]));
      }
    }
    const end = cartesian_state(p, runs.approach1[steps]);
    paths.set("rod", [end[0], end[2]], [end[1], end[3]]);
    paths.fit();
    // the largest difference between the formulations, state by state
    let difference = 0;
    for (const {name} of FORMULATIONS) {
      runs[name].forEach((y, k) => y.forEach((v, i) => {
        difference = Math.max(difference, Math.abs(v - runs.approach1[k][i]));
      }));
    }
    const gains = [get("alpha"), get("beta")];
    const stretch = ys => ys.map(y => rod_stretch(p, y)[0]);
    const plain = stretch(cartesianRun(p, y0, forces, [0, 0], dt, steps));
    const held = stretch(cartesianRun(p, y0, forces, gains, dt, steps));
    // from the first step on: at t = 0 the stretch is exactly 0, off a log scale
    drift.set("plain", times.slice(1), plain.slice(1));
    drift.set("baumgarte", times.slice(1), held.slice(1));
    drift.fit();
    driftLegend.replaceChildren(legend([
      ["c̈ = 0 (no stabilization)", DRIFT.plain],
      [`Baumgarte, α = ${format(gains[0])}, β = ${format(gains[1])} (1/s)`, DRIFT.baumgarte]]));
    const at = ys => format(Math.abs(ys[steps]), 2);
    summary.textContent = `Largest difference between the three formulations over ` +
      `${format(get("t_end"))} s: ${difference.toExponential(1)} (rounding: they integrate ` +
      `the same equations). The rod's stretch at the end, integrated in Cartesian coordinates: ` +
      `${at(plain)} m without stabilization, ${at(held)} m with it.`;
    last = {params: p, state: y0, forces, gains, dt, steps, runs, plain, held, difference};
  }

  for (const {controls: specs} of CONTROLS) {
    for (const s of specs) {
      model.on(`change:${s.name}`, () => { controls[s.name].set(model.get(s.name)); recompute(); });
    }
  }
  recompute();
  el.pmbExplorer = {
    physics: {approach1, approach2, newton_euler, approach2_cartesian, cartesian_state,
              rod_stretch, rk4},
    shown: () => last,
    summary: () => summary.textContent,
  };
}

export default {render};
