// tactile serve: the page's script (plain JavaScript, no dependencies).
// Every number shown is a field of the JSON the server's /api/ endpoints return, which is what
// `tactile ... --format json` prints; inputs are sent as the command's texts with units.
"use strict";

(() => {
  const $ = (id) => document.getElementById(id);
  const PREDICT_DEBOUNCE_MS = 80;
  const MAP_DEBOUNCE_MS = 250;
  const BAND_SAMPLES = "200";
  const BAND_SEED = "1";
  const MAP = { n: 30, tip: ["1um", "20um"], spacing: ["10um", "300um"] };

  const state = {
    presets: null,
    map: null,            // the last /api/sweep answer
    mapParams: null,      // the query it answers
    prediction: null,     // the last /api/predict answer shown
    skin: null,           // the last /api/skin/modulus answer
  };

  // ------------------------------------------------------------------ formatting

  const SUP = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷",
    8: "⁸", 9: "⁹" };
  const sup = (n) => String(n).split("").map((c) => SUP[c] ?? c).join("");
  const finite = (x) => typeof x === "number" && Number.isFinite(x);

  /** x with n significant digits; thousands grouped; scientific outside 1e-3..1e7. */
  function fmt(x, n = 3) {
    if (!finite(x)) return "–";
    if (x === 0) return "0";
    const a = Math.abs(x);
    if (a >= 1e-3 && a < 1e4) {
      const digits = Math.max(0, n - 1 - Math.floor(Math.log10(a)));
      return x.toFixed(Math.min(digits, 20));
    }
    if (a >= 1e4 && a < 1e7) return Math.round(x).toLocaleString("en-US");
    let e = Math.floor(Math.log10(a));
    let m = x / 10 ** e;
    if (Math.abs(Number(m.toFixed(n - 1))) >= 10) { m /= 10; e += 1; }
    return `${m.toFixed(n - 1)} × 10${sup(e)}`;
  }

  /** A quantity in an SI unit with the prefix that gives 1..1000. */
  function si(x, unit, n = 3, prefixes = "GMk_mµn") {
    if (!finite(x)) return "–";
    if (x === 0) return `0 ${unit}`;
    const table = { G: 1e9, M: 1e6, k: 1e3, _: 1, m: 1e-3, "µ": 1e-6, n: 1e-9 };
    const a = Math.abs(x);
    const order = prefixes.split("");
    for (const p of order) {
      if (a >= table[p] * 0.9995) return `${fmt(x / table[p], n)} ${p === "_" ? "" : p}${unit}`;
    }
    const last = order[order.length - 1];
    return `${fmt(x / table[last], n)} ${last === "_" ? "" : last}${unit}`;
  }
  const length = (m) => si(m, "m", 3, "_mµn");
  const um = (m) => (finite(m) ? `${fmt(m * 1e6)} µm` : "–");
  const force = (n) => si(n, "N", 3, "_mµ");
  const pressure = (p) => si(p, "Pa", 3, "GMk_");
  const area = (m2) => {
    if (!finite(m2)) return "–";
    return m2 >= 1e-8 ? `${fmt(m2 * 1e6)} mm²` : `${fmt(m2 * 1e12)} µm²`;
  };
  const tick = (x) => String(Number(x.toPrecision(3)));
  const int = (x) => (finite(x) ? Math.round(x).toLocaleString("en-US") : "–");
  const mu3 = (x) => (finite(x) ? x.toFixed(3) : "–");
  const ratio = (x) => (finite(x) ? `${fmt(x)} (${fmt(x * 100)} %)` : "–");

  function el(tag, attrs = {}, ...children) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) {
      if (k === "class") node.className = v;
      else if (k === "html") node.innerHTML = v;
      else node.setAttribute(k, v);
    }
    for (const c of children) node.append(c);
    return node;
  }

  function showError(id, message) {
    const node = $(id);
    if (!message) { node.hidden = true; node.textContent = ""; return; }
    node.textContent = message;
    node.hidden = false;
  }

  // ------------------------------------------------------------------ requests

  class ApiError extends Error {
    constructor(message, status) { super(message); this.name = "ApiError"; this.status = status; }
  }

  async function errorOf(resp) {
    let text = "";
    try { text = await resp.text(); } catch (_) { /* no body */ }
    try {
      const body = JSON.parse(text);
      if (body && body.detail !== undefined) {
        const detail = typeof body.detail === "string" ? body.detail : JSON.stringify(body.detail);
        return new ApiError(detail, resp.status);
      }
    } catch (_) { /* not JSON */ }
    return new ApiError(`HTTP ${resp.status} ${resp.statusText}${text ? ": " + text.slice(0, 300) : ""}`,
      resp.status);
  }

  async function request(url, options, as) {
    let resp;
    try {
      resp = await fetch(url, options);
    } catch (exc) {
      if (exc.name === "AbortError") throw exc;
      throw new ApiError(`the server did not answer (${exc.message}); is tactile serve running?`, 0);
    }
    if (!resp.ok) throw await errorOf(resp);
    return as === "blob" ? resp.blob() : as === "text" ? resp.text() : resp.json();
  }

  const query = (params) => new URLSearchParams(params).toString();
  const getJSON = (path, params, signal) =>
    request(params ? `${path}?${query(params)}` : path, { signal }, "json");
  const post = (path, form, signal, as = "json") =>
    request(path, { method: "POST", body: form, signal }, as);
  const aborted = (exc) => exc && exc.name === "AbortError";

  // ------------------------------------------------------------------ prediction inputs

  function loadText() {
    return (10 ** Number($("load").value)).toPrecision(3);     // "1.00", "2.00", "0.100"
  }

  function currentTexture() {
    const name = $("texture").value;
    if (name !== "custom") {
      const t = state.presets.textures[name];
      return { name, tip: t.tip_radius, spacing: t.spacing, material: t.material };
    }
    return { name, tip: Number($("tip-radius").value) * 1e-6,
      spacing: Number($("spacing").value) * 1e-6, material: null };
  }

  function predictParams() {
    const p = {};
    const texture = $("texture").value;
    if (texture === "custom") {
      const r = $("tip-radius").value.trim();
      const s = $("spacing").value.trim();
      if (!r) throw new ApiError("tip radius: enter a number of µm", 0);    // the API checks the rest
      if (!s) throw new ApiError("spacing: enter a number of µm", 0);
      p["tip-radius"] = `${r}um`;
      p.spacing = `${s}um`;
    } else {
      p.texture = texture;
    }
    p.load = `${loadText()}N`;
    p.skin = $("skin").value;
    if ($("countersurface").value) p.countersurface = $("countersurface").value;
    if ($("band-toggle").checked) { p.samples = BAND_SAMPLES; p.seed = BAND_SEED; }
    return p;
  }

  function populate(presets) {
    const tex = $("texture");
    for (const [name, t] of Object.entries(presets.textures)) {
      tex.append(el("option", { value: name },
        `${name} — R ${tick(t.tip_radius * 1e6)} µm, L ${tick(t.spacing * 1e6)} µm, ${t.material}`));
    }
    tex.append(el("option", { value: "custom" }, "custom tip radius and spacing"));
    tex.value = presets.textures["R5-L50"] ? "R5-L50" : Object.keys(presets.textures)[0];

    const skin = $("skin");
    for (const [name, s] of Object.entries(presets.skin_conditions)) {
      skin.append(el("option", { value: name },
        `${name} — W₁₂ ${tick(s.work_of_adhesion * 1e3)} mN/m, ${tick(s.hydration)} AU, β ${tick(s.loss_fraction)}`));
    }
    skin.value = presets.skin_conditions.normal ? "normal" : Object.keys(presets.skin_conditions)[0];

    const cs = $("countersurface");
    cs.append(el("option", { value: "" }, "default"));
    for (const [name, c] of Object.entries(presets.countersurfaces)) {
      const e = finite(c.young_modulus)
        ? ` — E ${pressure(c.young_modulus)}, ν ${fmt(c.poisson_ratio, 2)}${c.assumed ? " (assumed)" : ""}`
        : " — E ≫ E skin";
      cs.append(el("option", { value: name }, name + e));
    }

    const sp = $("skin-preset");
    for (const name of Object.keys(presets.skin_presets || {})) {
      const layers = presets.skin_presets[name].layers || [];
      sp.append(el("option", { value: name }, `${name}${layers.length ? ` — ${layers[0]}, ${layers.length} layers` : ""}`));
    }
    if (presets.version) $("version").textContent = `version ${presets.version} ·`;
    syncTextureInputs();
  }

  function syncTextureInputs() {
    const custom = $("texture").value === "custom";
    $("tip-radius").disabled = !custom;
    $("spacing").disabled = !custom;
    if (!custom) {
      const t = state.presets.textures[$("texture").value];
      $("tip-radius").value = String(Number((t.tip_radius * 1e6).toPrecision(6)));
      $("spacing").value = String(Number((t.spacing * 1e6).toPrecision(6)));
    }
    const def = $("countersurface").options[0];
    def.textContent = custom ? "default: rigid" : `texture's material (${currentTexture().material})`;
  }

  // ------------------------------------------------------------------ prediction

  let predictTimer = null;
  let predictCtrl = null;
  let predictSeq = 0;
  let lastInput = null;

  function schedulePredict() {
    lastInput = performance.now();
    clearTimeout(predictTimer);
    predictTimer = setTimeout(runPredict, PREDICT_DEBOUNCE_MS);
  }

  async function runPredict() {
    const seq = ++predictSeq;
    if (predictCtrl) predictCtrl.abort();
    const ctrl = new AbortController();
    predictCtrl = ctrl;
    const since = lastInput;
    let params;
    try {
      params = predictParams();
    } catch (exc) {
      showError("predict-error", exc.message);
      $("predict-panel").classList.add("stale");
      return;
    }
    try {
      const data = await getJSON("/api/predict", params, ctrl.signal);
      if (seq !== predictSeq) return;                 // a newer request was made
      renderPrediction(data, params);
      if (since !== null) {
        const ms = Math.round(performance.now() - since);
        $("mu").dataset.latencyMs = String(ms);
        $("latency").textContent = `updated ${ms} ms after the change`;
      }
    } catch (exc) {
      if (aborted(exc) || seq !== predictSeq) return;
      showError("predict-error", exc.message);
      $("predict-panel").classList.add("stale");
    }
  }

  function renderPrediction(d, params) {
    state.prediction = d;
    showError("predict-error", "");
    $("predict-panel").classList.remove("stale");
    const mu = d.friction_coefficient;
    const adh = d.adhesion_friction_coefficient;
    const def = d.deformation_friction_coefficient;
    $("mu").textContent = mu3(mu);
    $("mu").dataset.query = query(params);
    $("mu-adhesion").textContent = mu3(adh);
    $("mu-deformation").textContent = mu3(def);
    $("mu-adhesion-share").textContent = finite(mu) && mu > 0 ? `(${fmt((adh / mu) * 100, 2)} %)` : "";
    $("mu-deformation-share").textContent = finite(mu) && mu > 0 ? `(${fmt((def / mu) * 100, 2)} %)` : "";
    const v = $("validity");
    v.textContent = d.valid ? "valid" : "invalid";
    v.className = `badge ${d.valid ? "valid" : "invalid"}`;
    v.title = d.valid ? "within the model's limits (tactile predict: valid)"
      : "outside the model's limits: see the warnings";

    const w = $("warnings");
    w.replaceChildren(...(d.warnings || []).map((text) => el("li", {}, text)));

    const band = d.friction_coefficient_band;
    const bandLine = $("band-line");
    if (band) {
      $("band").textContent = `${mu3(band.p05)} – ${mu3(band.median)} – ${mu3(band.p95)}`;
      bandLine.hidden = false;
      bandLine.title = `p05 – median – p95 of ${band.samples} draws (seed ${band.seed ?? "random"}); `
        + `varied: ${(band.varied || []).join(", ")}`;
      if (!bandLine.querySelector(".muted")) bandLine.append(el("span", { class: "muted small" }));
      bandLine.querySelector(".muted").textContent =
        ` (p05 – median – p95 of ${band.samples} draws; varied: ${(band.varied || []).join(", ")})`;
    } else {
      $("band").textContent = "";
      bandLine.hidden = true;
    }
    drawBar(adh, def, band);
    renderNumbers(d);
    drawMap();            // moves the marker
  }

  function drawBar(adh, def, band) {
    const top = Math.max(adh + def, band ? band.p95 : 0);
    const scale = top <= 1 ? 1 : Math.ceil(top * 2) / 2;
    const pct = (x) => `${Math.max(0, Math.min(100, (x / scale) * 100))}%`;
    const bar = $("mu-bar");
    bar.querySelector(".adh").style.width = pct(adh);
    bar.querySelector(".def").style.left = pct(adh);
    bar.querySelector(".def").style.width = pct(def);
    const wh = bar.querySelector(".whisker");
    if (band) {
      wh.hidden = false;
      wh.style.left = pct(band.p05);
      wh.style.width = `calc(${pct(band.p95)} - ${pct(band.p05)})`;
    } else {
      wh.hidden = true;
    }
    const ticks = [];
    const step = scale <= 1 ? 0.25 : 0.5;
    for (let t = 0; t <= scale + 1e-9; t += step) {
      ticks.push(el("span", { style: `left:${(t / scale) * 100}%` }, t.toFixed(2)));
    }
    $("bar-scale").replaceChildren(...ticks);
  }

  function renderNumbers(d) {
    const i = d.inputs || {};
    const rows = [
      ["Contact"],
      ["real contact area A_real", area(d.real_contact_area)],
      ["contact ratio A_real/A₀", ratio(d.contact_ratio)],
      ["relative indentation a/R", fmt(d.relative_indentation)],
      ["apparent contact area A₀", area(d.apparent_contact_area)],
      ["ridge contact area A₁", area(d.ridge_contact_area)],
      ["asperity contact radius a", length(d.asperity_contact_radius)],
      ["asperity indentation δ", length(d.asperity_indentation)],
      ["asperities in contact", int(d.asperities_in_contact)],
      ["asperity modulus E*", pressure(d.asperity_modulus)],
      ["Forces"],
      ["friction force F_μ", force(d.friction_force)],
      ["adhesion force", force(d.adhesion_force)],
      ["apparent load F_app", force(d.apparent_load)],
      ["interfacial shear strength τ", pressure(d.shear_strength)],
      ["Inputs"],
      ["tip radius R, spacing L", `${length(i.tip_radius)}, ${length(i.spacing)}`],
      ["normal load F", force(i.normal_load)],
      ["skin", `${i.skin ?? "–"}: W₁₂ ${fmt((i.work_of_adhesion ?? NaN) * 1e3)} mN/m, `
        + `${fmt(i.hydration)} AU, β ${fmt(i.loss_fraction)}`],
      ["countersurface", `${i.countersurface ?? "rigid"}${finite(i.countersurface_young_modulus)
        ? `, E ${pressure(i.countersurface_young_modulus)}` : ""}`],
      ["shear law", `${i.shear_law ?? "–"}${finite(i.adhesion_coefficient)
        ? ` (μ_adh coefficient ${fmt(i.adhesion_coefficient, 4)})` : ""}`],
      ["finger", i.finger ?? "–"],
    ];
    if (i.calibration_points && i.calibration_points.length) {
      // mu on a point of the calibration is fitted, not predicted (tactile predict says so too)
      rows.push(["fitted, not held out", `the calibration was fitted on ${i.calibration_points.join(", ")}`]);
    }
    const body = $("predict-numbers").tBodies[0];
    body.replaceChildren(...rows.map(([k, v]) => (v === undefined
      ? el("tr", { class: "group" }, el("td", { colspan: "2" }, k))
      : el("tr", {}, el("td", {}, k), el("td", { class: "v" }, v)))));
    if (i.calibration) body.lastChild.title = i.calibration;
  }

  // ------------------------------------------------------------------ design map

  let mapTimer = null;
  let mapCtrl = null;
  let mapSeq = 0;
  let mapGeometry = null;

  function scheduleMap(delay = MAP_DEBOUNCE_MS) {
    clearTimeout(mapTimer);
    mapTimer = setTimeout(runMap, delay);
  }

  async function runMap() {
    const params = {
      "tip-radius": `${MAP.tip[0]}:${MAP.tip[1]}:${MAP.n}:log`,
      spacing: `${MAP.spacing[0]}:${MAP.spacing[1]}:${MAP.n}:log`,
      load: `${loadText()}N`,
      skin: $("skin").value,
    };
    // the countersurface chosen on the page (none chosen: rigid, the thesis's assumption)
    if ($("countersurface").value) params.countersurface = $("countersurface").value;
    const seq = ++mapSeq;
    if (mapCtrl) mapCtrl.abort();         // a request in flight is for other inputs
    if (state.map && query(state.mapParams) === query(params)) {
      $("map-status").textContent = "";
      return;                             // the map shown is for these inputs
    }
    const ctrl = new AbortController();
    mapCtrl = ctrl;
    $("map-status").textContent = "computing …";
    try {
      const data = await getJSON("/api/sweep", params, ctrl.signal);
      if (seq !== mapSeq) return;
      state.map = data;
      state.mapParams = params;
      showError("map-error", "");
      $("map-status").textContent = "";
      drawMap();
    } catch (exc) {
      if (aborted(exc) || seq !== mapSeq) return;
      $("map-status").textContent = "";
      showError("map-error", exc.message);
    }
  }

  const VIRIDIS = ["#440154", "#482878", "#3e4989", "#31688e", "#26828e", "#1f9e89",
    "#35b779", "#6ece58", "#b5de2b", "#fde725"].map((h) => [1, 3, 5].map((k) => parseInt(h.slice(k, k + 2), 16)));

  function colour(t) {
    const x = Math.max(0, Math.min(1, t)) * (VIRIDIS.length - 1);
    const k = Math.min(VIRIDIS.length - 2, Math.floor(x));
    const f = x - k;
    const c = VIRIDIS[k].map((a, j) => Math.round(a + (VIRIDIS[k + 1][j] - a) * f));
    return `rgb(${c[0]},${c[1]},${c[2]})`;
  }

  function logEdges(values) {
    const l = values.map(Math.log10);
    const n = l.length;
    if (n === 1) return [l[0] - 0.5, l[0] + 0.5];
    const e = [l[0] - (l[1] - l[0]) / 2];
    for (let k = 1; k < n; k++) e.push((l[k - 1] + l[k]) / 2);
    e.push(l[n - 1] + (l[n - 1] - l[n - 2]) / 2);
    return e;
  }

  function logTicks(lo, hi) {           // 1, 2, 5 x 10^k within [lo, hi] (values, not logs)
    const out = [];
    for (let e = Math.floor(Math.log10(lo)) - 1; e <= Math.ceil(Math.log10(hi)) + 1; e++) {
      for (const m of [1, 2, 5]) {
        const v = m * 10 ** e;
        if (v >= lo * 0.999 && v <= hi * 1.001) out.push(v);
      }
    }
    return out;
  }

  function niceTicks(lo, hi, count = 6) {
    const span = hi - lo || Math.abs(hi) || 1;
    const raw = span / count;
    const mag = 10 ** Math.floor(Math.log10(raw));
    const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) || raw;
    const out = [];
    for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-6; t += step) out.push(t);
    return { ticks: out, step };
  }

  let hatch = null;
  function hatchPattern(ctx) {
    if (hatch) return ctx.createPattern(hatch, "repeat");
    hatch = document.createElement("canvas");
    hatch.width = 8;
    hatch.height = 8;
    const h = hatch.getContext("2d");
    h.fillStyle = "rgba(255,255,255,0.45)";
    h.fillRect(0, 0, 8, 8);
    h.strokeStyle = "rgba(30,30,30,0.75)";
    h.lineWidth = 1.2;
    h.beginPath();
    h.moveTo(-2, 10); h.lineTo(10, -2);
    h.moveTo(-2, 2); h.lineTo(2, -2);
    h.moveTo(6, 10); h.lineTo(10, 6);
    h.stroke();
    return ctx.createPattern(hatch, "repeat");
  }

  function drawMap() {
    const canvas = $("design-map");
    const cssW = Math.max(320, Math.round(canvas.clientWidth || 600));
    const cssH = Math.round(cssW * 0.72);
    const dpr = window.devicePixelRatio || 1;
    if (canvas.width !== Math.round(cssW * dpr) || canvas.height !== Math.round(cssH * dpr)) {
      canvas.width = Math.round(cssW * dpr);
      canvas.height = Math.round(cssH * dpr);
    }
    canvas.style.height = `${cssH}px`;
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, cssW, cssH);
    const d = state.map;
    if (!d) {
      ctx.fillStyle = "#5d6873";
      ctx.font = "14px system-ui, sans-serif";
      ctx.fillText("computing the design map …", 20, 30);
      return;
    }
    const field = $("map-field").value;
    const values = d.fields[field];
    const valid = d.fields.valid;
    const tips = d.axes.tip_radius;
    const spacings = d.axes.spacing;
    const xe = logEdges(tips);
    const ye = logEdges(spacings);
    const plot = { x: 64, y: 14, w: cssW - 64 - 96, h: cssH - 14 - 50 };
    const X = (lg) => plot.x + ((lg - xe[0]) / (xe[xe.length - 1] - xe[0])) * plot.w;
    const Y = (lg) => plot.y + plot.h - ((lg - ye[0]) / (ye[ye.length - 1] - ye[0])) * plot.h;

    // colours: the 2-98 % range of the valid cells (all cells when none is valid), on a log
    // scale when positive (mu varies by factors), the end colours beyond it
    let inside = [];
    for (const pass of [true, false]) {
      tips.forEach((_, i) => spacings.forEach((__, j) => {
        const v = values[i][j];
        if (finite(v) && (!pass || valid[i][j])) inside.push(v);
      }));
      if (inside.length) break;
    }
    inside = inside.sort((p, q) => p - q);
    const quantile = (p) => inside[Math.round(p * (inside.length - 1))];
    let lo = inside.length ? quantile(0.02) : 0;
    let hi = inside.length ? quantile(0.98) : 1;
    if (hi - lo < 1e-9) { hi = lo + 1e-3; }
    const logScale = lo > 0;
    const norm = logScale ? Math.log : (v) => v;
    const t = (v) => (norm(v) - norm(lo)) / (norm(hi) - norm(lo));

    const invalid = new Path2D();
    for (let i = 0; i < tips.length; i++) {
      for (let j = 0; j < spacings.length; j++) {
        const x0 = X(xe[i]);
        const x1 = X(xe[i + 1]);
        const y0 = Y(ye[j + 1]);
        const y1 = Y(ye[j]);
        const v = values[i][j];
        ctx.fillStyle = finite(v) ? colour(t(v)) : "#c9ced4";
        ctx.fillRect(x0, y0, x1 - x0 + 0.6, y1 - y0 + 0.6);
        if (!valid[i][j]) invalid.rect(x0, y0, x1 - x0, y1 - y0);
      }
    }
    ctx.fillStyle = hatchPattern(ctx);
    ctx.fill(invalid);

    // frame and axes
    ctx.strokeStyle = "#333";
    ctx.lineWidth = 1;
    ctx.strokeRect(plot.x, plot.y, plot.w, plot.h);
    ctx.fillStyle = "#1d232a";
    ctx.font = "12px system-ui, sans-serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (const v of logTicks(10 ** xe[0], 10 ** xe[xe.length - 1])) {
      const x = X(Math.log10(v));
      ctx.beginPath(); ctx.moveTo(x, plot.y + plot.h); ctx.lineTo(x, plot.y + plot.h + 5); ctx.stroke();
      ctx.fillText(tick(v * 1e6), x, plot.y + plot.h + 7);
    }
    ctx.fillText("tip radius R [µm]", plot.x + plot.w / 2, plot.y + plot.h + 26);
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (const v of logTicks(10 ** ye[0], 10 ** ye[ye.length - 1])) {
      const y = Y(Math.log10(v));
      ctx.beginPath(); ctx.moveTo(plot.x - 5, y); ctx.lineTo(plot.x, y); ctx.stroke();
      ctx.fillText(tick(v * 1e6), plot.x - 7, y);
    }
    ctx.save();
    ctx.translate(16, plot.y + plot.h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = "center";
    ctx.fillText("spacing L [µm]", 0, 0);
    ctx.restore();

    // colour bar
    const cb = { x: plot.x + plot.w + 18, y: plot.y, w: 14, h: plot.h * 0.78 };
    const grad = ctx.createLinearGradient(0, cb.y + cb.h, 0, cb.y);
    VIRIDIS.forEach((_, k) => grad.addColorStop(k / (VIRIDIS.length - 1), colour(k / (VIRIDIS.length - 1))));
    ctx.fillStyle = grad;
    ctx.fillRect(cb.x, cb.y, cb.w, cb.h);
    ctx.strokeRect(cb.x, cb.y, cb.w, cb.h);
    ctx.fillStyle = "#1d232a";
    ctx.textAlign = "left";
    const nt = niceTicks(lo, hi, 5);
    const mant = nt.step / 10 ** Math.floor(Math.log10(nt.step));
    const dec = Math.max(0, Math.ceil(-Math.log10(nt.step) - 1e-9)) + (Math.abs(mant - 2.5) < 1e-9 ? 1 : 0);
    for (const v of nt.ticks) {
      const y = cb.y + cb.h - t(v) * cb.h;
      ctx.beginPath(); ctx.moveTo(cb.x + cb.w, y); ctx.lineTo(cb.x + cb.w + 4, y); ctx.stroke();
      ctx.fillText(v.toFixed(Math.min(dec, 4)), cb.x + cb.w + 6, y);
    }
    const label = { friction_coefficient: "μ", adhesion_friction_coefficient: "μ adh",
      deformation_friction_coefficient: "μ def" }[field] || field;
    ctx.textBaseline = "bottom";
    ctx.fillText(label, cb.x, cb.y + cb.h + 18);
    // hatch legend
    const hy = cb.y + cb.h + 26;
    ctx.fillStyle = "#888";
    ctx.fillRect(cb.x, hy, cb.w, 14);
    ctx.fillStyle = hatchPattern(ctx);
    ctx.fillRect(cb.x, hy, cb.w, 14);
    ctx.strokeRect(cb.x, hy, cb.w, 14);
    ctx.fillStyle = "#1d232a";
    ctx.textBaseline = "middle";
    ctx.fillText("invalid", cb.x + cb.w + 5, hy + 7);

    // the current texture
    const cur = state.presets ? currentTexture() : null;
    if (cur && cur.tip > 0 && cur.spacing > 0) {
      const lx = Math.log10(cur.tip);
      const ly = Math.log10(cur.spacing);
      if (lx >= xe[0] && lx <= xe[xe.length - 1] && ly >= ye[0] && ly <= ye[ye.length - 1]) {
        const x = X(lx);
        const y = Y(ly);
        ctx.beginPath();
        ctx.arc(x, y, 7, 0, 2 * Math.PI);
        ctx.lineWidth = 3;
        ctx.strokeStyle = "#fff";
        ctx.stroke();
        ctx.lineWidth = 1.5;
        ctx.strokeStyle = "#c0142b";
        ctx.stroke();
        ctx.lineWidth = 1;
        const text = cur.name === "custom" ? "current" : cur.name;
        ctx.font = "bold 12px system-ui, sans-serif";
        ctx.textAlign = x > plot.x + plot.w - 70 ? "right" : "left";
        ctx.textBaseline = "bottom";
        const tx = x + (ctx.textAlign === "left" ? 9 : -9);
        ctx.lineWidth = 3;
        ctx.strokeStyle = "rgba(255,255,255,0.9)";
        ctx.strokeText(text, tx, y - 6);
        ctx.fillStyle = "#c0142b";
        ctx.fillText(text, tx, y - 6);
        ctx.lineWidth = 1;
      }
    }

    mapGeometry = { plot, xe, ye };
    canvas.dataset.plot = [plot.x, plot.y, plot.w, plot.h].map((v) => v.toFixed(1)).join(",");
    canvas.dataset.points = String(d.points);
    canvas.dataset.query = query(state.mapParams);
    const p = state.mapParams;
    const cs = state.prediction && state.prediction.inputs ? state.prediction.inputs.countersurface : null;
    const mapCs = p.countersurface || "rigid";
    $("map-caption").textContent = `${label} from tactile sweep at F = ${p.load.replace("N", " N")}, `
      + `skin ${p.skin}, on ${mapCs === "rigid" ? "a rigid countersurface" : mapCs}`
      + `${cs && cs !== mapCs ? ` (the prediction is on ${cs}: choose it as the countersurface `
        + "to map it)" : ""}; `
      + `${tips.length} × ${spacings.length} log-spaced points, ${d.valid_points} valid; `
      + `hatched: outside the model's validity. Colours: ${logScale ? "log" : "linear"} scale over `
      + `the 2–98 % range of the valid cells (${fmt(lo)}–${fmt(hi)}), the end colours beyond it.`;
  }

  function mapCell(event) {
    if (!mapGeometry || !state.map) return null;
    const rect = $("design-map").getBoundingClientRect();
    const x = event.clientX - rect.left;
    const y = event.clientY - rect.top;
    const { plot, xe, ye } = mapGeometry;
    if (x < plot.x || x > plot.x + plot.w || y < plot.y || y > plot.y + plot.h) return null;
    const lx = xe[0] + ((x - plot.x) / plot.w) * (xe[xe.length - 1] - xe[0]);
    const ly = ye[0] + ((plot.y + plot.h - y) / plot.h) * (ye[ye.length - 1] - ye[0]);
    const cellOf = (edges, v) => {
      let k = 0;
      while (k < edges.length - 2 && edges[k + 1] <= v) k++;
      return k;
    };
    return { i: cellOf(xe, lx), j: cellOf(ye, ly) };
  }

  function onMapHover(event) {
    const cell = mapCell(event);
    if (!cell) { $("map-readout").textContent = "Hover for a value; click a cell to load its tip radius and spacing."; return; }
    const d = state.map;
    const { i, j } = cell;
    const f = d.fields;
    $("map-readout").textContent = `R = ${um(d.axes.tip_radius[i])}, L = ${um(d.axes.spacing[j])}: `
      + `μ = ${mu3(f.friction_coefficient[i][j])} (adhesion ${mu3(f.adhesion_friction_coefficient[i][j])}, `
      + `deformation ${mu3(f.deformation_friction_coefficient[i][j])}), `
      + `${f.valid[i][j] ? "valid" : "invalid"} — click to load`;
  }

  function onMapClick(event) {
    const cell = mapCell(event);
    if (!cell) return;
    const d = state.map;
    const r = Number((d.axes.tip_radius[cell.i] * 1e6).toPrecision(3));
    const s = Number((d.axes.spacing[cell.j] * 1e6).toPrecision(3));
    $("texture").value = "custom";
    syncTextureInputs();
    $("tip-radius").value = String(r);
    $("spacing").value = String(s);
    drawMap();
    schedulePredict();
  }

  // ------------------------------------------------------------------ skin modulus

  let skinCtrl = null;
  let skinSeq = 0;
  let skinGeometry = null;
  const SVG = "http://www.w3.org/2000/svg";

  function svg(tag, attrs = {}, text) {
    const node = document.createElementNS(SVG, tag);
    for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
    if (text !== undefined) node.textContent = text;
    return node;
  }

  async function runSkin() {
    const exact = $("skin-method").value === "exact";
    $("skin-band").disabled = exact;
    const params = { "length-scale": "1um:10mm:60:log", "skin-preset": $("skin-preset").value,
      method: $("skin-method").value };
    if ($("skin-band").checked && !exact) params.band = "true";
    const seq = ++skinSeq;
    if (skinCtrl) skinCtrl.abort();
    const ctrl = new AbortController();
    skinCtrl = ctrl;
    $("skin-caption").textContent = "computing …";
    try {
      const data = await getJSON("/api/skin/modulus", params, ctrl.signal);
      if (seq !== skinSeq) return;
      state.skin = data;
      showError("skin-error", "");
      drawSkin();
    } catch (exc) {
      if (aborted(exc) || seq !== skinSeq) return;
      $("skin-caption").textContent = "";
      showError("skin-error", exc.message);
    }
  }

  function decadeLabel(v, unit) {
    return si(v, unit, 3, unit === "Pa" ? "GMk_" : "_mµn").replace(/\.0+ /, " ");
  }

  function drawSkin() {
    const d = state.skin;
    const plotEl = $("skin-plot");
    const W = 600;
    const H = 380;
    const plot = { x: 84, y: 14, w: W - 84 - 26, h: H - 14 - 52 };
    const a = d.length_scale;
    const E = d.effective_modulus;
    const lo = d.effective_modulus_min;
    const hi = d.effective_modulus_max;
    const all = [...E, ...(lo || []), ...(hi || [])].filter((v) => finite(v) && v > 0);
    const xl = [Math.floor(Math.log10(Math.min(...a)) + 1e-9), Math.ceil(Math.log10(Math.max(...a)) - 1e-9)];
    const yl = [Math.floor(Math.log10(Math.min(...all))), Math.ceil(Math.log10(Math.max(...all)))];
    const X = (v) => plot.x + ((Math.log10(v) - xl[0]) / (xl[1] - xl[0])) * plot.w;
    const Y = (v) => plot.y + plot.h - ((Math.log10(v) - yl[0]) / (yl[1] - yl[0])) * plot.h;
    const kids = [];
    // grid
    for (let e = xl[0]; e <= xl[1]; e++) {
      for (let m = 1; m < 10; m++) {
        const v = m * 10 ** e;
        if (Math.log10(v) > xl[1] + 1e-9) break;
        kids.push(svg("line", { x1: X(v), x2: X(v), y1: plot.y, y2: plot.y + plot.h,
          class: m === 1 ? "grid major" : "grid", stroke: m === 1 ? "#cfd5db" : "#eef1f4" }));
      }
      kids.push(svg("text", { x: X(10 ** e), y: plot.y + plot.h + 16, "text-anchor": "middle",
        "font-size": 12, fill: "#1d232a" }, decadeLabel(10 ** e, "m")));
    }
    for (let e = yl[0]; e <= yl[1]; e++) {
      for (let m = 1; m < 10; m++) {
        const v = m * 10 ** e;
        if (Math.log10(v) > yl[1] + 1e-9) break;
        kids.push(svg("line", { x1: plot.x, x2: plot.x + plot.w, y1: Y(v), y2: Y(v),
          stroke: m === 1 ? "#cfd5db" : "#eef1f4" }));
      }
      kids.push(svg("text", { x: plot.x - 6, y: Y(10 ** e) + 4, "text-anchor": "end",
        "font-size": 12, fill: "#1d232a" }, decadeLabel(10 ** e, "Pa")));
    }
    if (lo && hi) {
      const pts = a.map((v, k) => `${X(v)},${Y(hi[k])}`).concat(
        a.map((v, k) => `${X(v)},${Y(lo[k])}`).reverse());
      kids.push(svg("polygon", { points: pts.join(" "), fill: "rgba(36,99,166,0.16)",
        stroke: "rgba(36,99,166,0.35)", "stroke-width": 1 }));
    }
    kids.push(svg("polyline", { points: a.map((v, k) => `${X(v)},${Y(E[k])}`).join(" "),
      fill: "none", stroke: "#2463a6", "stroke-width": 2.2 }));
    kids.push(svg("rect", { x: plot.x, y: plot.y, width: plot.w, height: plot.h, fill: "none",
      stroke: "#333" }));
    kids.push(svg("text", { x: plot.x + plot.w / 2, y: H - 12, "text-anchor": "middle",
      "font-size": 13, fill: "#1d232a" }, "contact length scale a"));
    kids.push(svg("text", { x: 14, y: plot.y + plot.h / 2, "text-anchor": "middle",
      "font-size": 13, fill: "#1d232a", transform: `rotate(-90 14 ${plot.y + plot.h / 2})` },
    "effective modulus E*eff(a)"));
    // legend
    const lg = svg("g", { transform: `translate(${plot.x + plot.w - 190},${plot.y + 10})` });
    lg.append(svg("rect", { x: 0, y: 0, width: 182, height: lo ? 42 : 24, fill: "rgba(255,255,255,0.9)",
      stroke: "#cfd5db" }));
    lg.append(svg("line", { x1: 8, x2: 30, y1: 12, y2: 12, stroke: "#2463a6", "stroke-width": 2.2 }));
    lg.append(svg("text", { x: 36, y: 16, "font-size": 12 }, `${d.inputs?.skin_preset ?? ""} (${d.method})`));
    if (lo) {
      lg.append(svg("rect", { x: 8, y: 24, width: 22, height: 10, fill: "rgba(36,99,166,0.16)",
        stroke: "rgba(36,99,166,0.35)" }));
      lg.append(svg("text", { x: 36, y: 34, "font-size": 12 }, "band: Paper B ranges"));
    }
    kids.push(lg);
    const cursor = svg("g", { class: "cursor", visibility: "hidden" });
    cursor.append(svg("line", { y1: plot.y, y2: plot.y + plot.h, stroke: "#888", "stroke-dasharray": "3 3" }));
    cursor.append(svg("circle", { r: 4, fill: "#c0142b" }));
    kids.push(cursor);
    plotEl.replaceChildren(...kids);
    skinGeometry = { plot, X, Y, xl, W, H, cursor };
    plotEl.dataset.points = String(a.length);
    $("skin-caption").textContent = `${d.quantity ?? "E*eff(a)"}, ${a.length} length scales; `
      + `${d.inputs?.source ?? ""}${lo ? "; shaded: the envelope over the Paper B Table 2 ranges" : ""}.`;
  }

  function onSkinHover(event) {
    const d = state.skin;
    if (!d || !skinGeometry) return;
    const { plot, X, Y, xl, W, cursor } = skinGeometry;
    const rect = $("skin-plot").getBoundingClientRect();
    const x = ((event.clientX - rect.left) / rect.width) * W;
    if (x < plot.x || x > plot.x + plot.w) { cursor.setAttribute("visibility", "hidden"); return; }
    const lx = xl[0] + ((x - plot.x) / plot.w) * (xl[1] - xl[0]);
    let k = 0;
    d.length_scale.forEach((v, n) => {
      if (Math.abs(Math.log10(v) - lx) < Math.abs(Math.log10(d.length_scale[k]) - lx)) k = n;
    });
    const a = d.length_scale[k];
    const E = d.effective_modulus[k];
    cursor.setAttribute("visibility", "visible");
    cursor.querySelector("line").setAttribute("x1", X(a));
    cursor.querySelector("line").setAttribute("x2", X(a));
    cursor.querySelector("circle").setAttribute("cx", X(a));
    cursor.querySelector("circle").setAttribute("cy", Y(E));
    const band = d.effective_modulus_min
      ? ` (band ${pressure(d.effective_modulus_min[k])} – ${pressure(d.effective_modulus_max[k])})` : "";
    $("skin-readout").textContent = `a = ${length(a)}: E*eff = ${pressure(E)}${band}, `
      + `local exponent d ln E / d ln a = ${fmt(d.local_exponent?.[k])}`;
  }

  // ------------------------------------------------------------------ recording

  let recCtrl = null;
  let recSeq = 0;
  const recUrls = [];

  function setDownload(id, blob) {
    const a = $(id);
    if (blob) {
      const url = URL.createObjectURL(blob);
      recUrls.push(url);
      a.href = url;
      a.classList.remove("disabled");
      a.setAttribute("aria-disabled", "false");
    } else {
      a.removeAttribute("href");
      a.classList.add("disabled");
      a.setAttribute("aria-disabled", "true");
    }
  }

  function clearRecording() {
    while (recUrls.length) URL.revokeObjectURL(recUrls.pop());
    setDownload("download-csv", null);
    setDownload("download-json", null);
    $("stroke-table").tBodies[0].replaceChildren();
    document.querySelector("#recording-panel .rec-body").classList.remove("has-data");
    $("recording-summary").replaceChildren();
    $("recording-warnings").replaceChildren();
    const img = $("recording-plot");
    img.hidden = true;
    img.removeAttribute("src");
  }

  async function runRecording() {
    const file = $("recording-file").files[0];
    if (!file) return;
    const seq = ++recSeq;
    if (recCtrl) recCtrl.abort();
    const ctrl = new AbortController();
    recCtrl = ctrl;
    const form = () => {
      const f = new FormData();
      f.append("file", file, file.name);
      f.append("towards", $("towards").value);
      return f;
    };
    showError("recording-error", "");
    clearRecording();
    const status = $("recording-status");
    status.textContent = `analysing ${file.name} …`;
    try {
      const data = await post("/api/analyze", form(), ctrl.signal);
      if (seq !== recSeq) return;
      renderRecording(data);
      setDownload("download-json", new Blob([JSON.stringify(data, null, 2) + "\n"],
        { type: "application/json" }));
      status.textContent = "drawing the plot …";
      const png = await post("/api/analyze/plot", form(), ctrl.signal, "blob");
      if (seq !== recSeq) return;
      const url = URL.createObjectURL(png);
      recUrls.push(url);
      const img = $("recording-plot");
      img.src = url;
      img.hidden = false;
      status.textContent = "writing the CSV …";
      const csv = await post("/api/analyze/csv", form(), ctrl.signal, "blob");
      if (seq !== recSeq) return;
      setDownload("download-csv", new Blob([csv], { type: "text/csv" }));
      status.textContent = "";
    } catch (exc) {
      if (aborted(exc) || seq !== recSeq) return;
      status.textContent = "";
      showError("recording-error", exc.message);
    }
  }

  function renderRecording(data) {
    const file = (data.files || [])[0];
    const body = $("stroke-table").tBodies[0];
    if (!file) { body.replaceChildren(); return; }
    const strokes = file.strokes || [];
    document.querySelector("#recording-panel .rec-body").classList.add("has-data");
    body.replaceChildren(...strokes.map((s) => {
      const slip = s.stick_slip
        ? `yes: ${s.stick_slip_events} slips, ${fmt(s.stick_slip_frequency)} Hz`
        : "no";
      const row = el("tr", { class: s.stick_slip ? "slip" : "" },
        el("td", {}, String(s.index)),
        el("td", {}, s.direction ?? "–"),
        el("td", {}, `${fmt(s.steady_start)} – ${fmt(s.steady_end)}`),
        el("td", {}, mu3(s.friction_coefficient)),
        el("td", {}, mu3(s.friction_coefficient_sd)),
        el("td", {}, mu3(s.normal_load)),
        el("td", {}, mu3(s.peak_friction_coefficient)),
        el("td", {}, fmt(s.friction_rate)),
        el("td", {}, slip));
      if (s.stick_slip) row.lastChild.title = `amplitude Δμ ${mu3(s.stick_slip_amplitude)}`;
      return row;
    }));
    const count = (dir) => strokes.filter((s) => s.direction === dir).length;
    const slips = strokes.filter((s) => s.stick_slip).length;
    const dl = el("dl");
    const add = (k, v) => dl.append(el("dt", {}, k), el("dd", {}, v));
    add("file", file.path);
    add("duration", `${fmt(file.duration)} s, ${file.samples ?? "–"} samples`
      + `${finite(file.excluded_samples) ? ` (${file.excluded_samples} below the minimum load)` : ""}`);
    add("strokes", `${strokes.length} (${count("towards")} towards, ${count("away")} away`
      + `${count("unknown") ? `, ${count("unknown")} unknown` : ""}), ${slips} with stick-slip`);
    add("mean μ ± SD", `${mu3(file.friction_coefficient)} ± ${mu3(file.friction_coefficient_sd)} `
      + "(over the strokes, population SD)");
    if (data.repeats) add("repeats", JSON.stringify(data.repeats));
    $("recording-summary").replaceChildren(dl);
    $("recording-warnings").replaceChildren(...(file.warnings || []).map((w) => el("li", {}, w)));
  }

  // ------------------------------------------------------------------ topography

  let topoCtrl = null;
  let topoSeq = 0;

  async function runTopography() {
    const file = $("topography-file").files[0];
    $("topography-at").textContent = `${loadText()} N, ${$("skin").value}`;
    if (!file) return;
    const seq = ++topoSeq;
    if (topoCtrl) topoCtrl.abort();
    const ctrl = new AbortController();
    topoCtrl = ctrl;
    const form = new FormData();
    form.append("file", file, file.name);
    const unit = $("topography-unit").value.trim();
    const size = $("topography-size").value.trim();
    if (unit) form.append("unit", unit);
    if (size) form.append("size", size);
    form.append("detrend", $("topography-detrend").value);
    form.append("load", `${loadText()}N`);
    form.append("skin", $("skin").value);
    showError("topography-error", "");
    $("topography-result").replaceChildren(el("p", { class: "muted" }, `reading ${file.name} …`));
    try {
      const data = await post("/api/topography", form, ctrl.signal);
      if (seq !== topoSeq) return;
      renderTopography(data);
    } catch (exc) {
      if (aborted(exc) || seq !== topoSeq) return;
      $("topography-result").replaceChildren();
      showError("topography-error", exc.message);
    }
  }

  function renderTopography(d) {
    const sections = [];
    const dlOf = (rows) => {
      const dl = el("dl");
      for (const [k, v] of rows) {
        if (v !== null && v !== undefined && v !== "–") dl.append(el("dt", {}, k), el("dd", {}, v));
      }
      return dl;
    };
    const section = (title, rows, ...extra) => {
      sections.push(el("div", { class: "topo-section" }, el("h3", {}, title), ...extra, dlOf(rows)));
    };
    const s = d.surface || {};
    const st = d.statistics || {};
    const p = d.prediction;
    if (p) {
      const i = p.inputs || {};
      const head = el("p", {}, "μ = ",
        el("span", { class: "mu-small", id: "topography-mu" }, mu3(p.friction_coefficient)),
        ` (adhesion ${mu3(p.adhesion_friction_coefficient)}, deformation `
        + `${mu3(p.deformation_friction_coefficient)}) `,
        el("span", { class: `badge ${p.valid ? "valid" : "invalid"}` }, p.valid ? "valid" : "invalid"));
      section("Prediction", [
        ["normal load F", force(i.normal_load)],
        ["skin, countersurface", `${i.skin ?? "–"}, ${i.countersurface ?? "–"}`],
        ["real contact area A_real", area(p.real_contact_area)],
        ["contact ratio A_real/A₀", ratio(p.contact_ratio)],
        ["relative indentation a/R", fmt(p.relative_indentation)],
        ["mean contact radius", length(p.mean_contact_radius)],
        ["summits in contact (finger, scan)", finite(p.summits_in_contact)
          ? `${int(p.summits_in_contact)}, ${int(p.summits_in_contact_scan)}` : null],
        ["separation", length(p.separation)],
        ["adhesion force", force(p.adhesion_force)],
        ["apparent load F_app", force(p.apparent_load)],
        ["shear strength τ", pressure(p.shear_strength)],
      ], head);
      const ws = p.warnings || [];
      if (ws.length) {
        sections[sections.length - 1].append(el("ul", { class: "warnings" },
          ...ws.map((w) => el("li", {}, w))));
      }
    }
    section("Statistics", [
      ["Sq (rms height)", length(st.rms_height)],
      ["Sa (mean absolute height)", length(st.mean_absolute_height)],
      ["rms slope", finite(st.rms_slope) ? `${fmt(st.rms_slope)} (–)` : null],
      ["rms curvature", finite(st.rms_curvature) ? `${fmt(st.rms_curvature * 1e-3)} 1/mm` : null],
      ["peak to valley", length(st.peak_to_valley)],
      ["max height", length(st.max_height)],
      ["skewness, kurtosis", finite(st.skewness) ? `${fmt(st.skewness)}, ${fmt(st.kurtosis)}` : null],
      ["Hurst exponent (PSD)", finite(d.power_spectrum?.hurst_exponent)
        ? fmt(d.power_spectrum.hurst_exponent) : null],
    ]);
    const sm = (p && p.summits) || d.summits || {};
    const sizes = st.physical_sizes || s.physical_sizes;
    const grid = st.nb_grid_pts || s.nb_grid_pts;
    section("Summits and scan", [
      ["summits in the scan", finite(sm.count) ? int(sm.count) : null],
      ["summit density", finite(sm.density) ? `${fmt(sm.density * 1e-6)} 1/mm²` : null],
      ["summit radius (median, geo. mean)", finite(sm.radius_median)
        ? `${length(sm.radius_median)}, ${length(sm.radius_geometric_mean)}` : null],
      ["summit height mean ± SD", finite(sm.height_mean)
        ? `${length(sm.height_mean)} ± ${length(sm.height_std)}` : null],
      ["in contact (in the scan)", finite(sm.in_contact) ? int(sm.in_contact) : null],
      ["file", s.source ?? s.name],
      ["grid", grid ? `${grid.join(" × ")} points` : null],
      ["scan size", sizes ? sizes.map(length).join(" × ") : null],
      ["pixel size", st.pixel_size ? st.pixel_size.map(length).join(" × ") : null],
      ["detrend", s.detrend],
    ]);
    $("topography-result").replaceChildren(...sections);
  }

  // ------------------------------------------------------------------ wiring

  function onLoadInput() {
    $("load-value").textContent = `${loadText()} N`;
    $("topography-at").textContent = `${loadText()} N, ${$("skin").value}`;
    schedulePredict();
    scheduleMap();
  }

  function wire() {
    $("texture").addEventListener("change", () => { syncTextureInputs(); drawMap(); schedulePredict(); });
    for (const id of ["tip-radius", "spacing"]) {
      $(id).addEventListener("input", () => { drawMap(); schedulePredict(); });
    }
    $("load").addEventListener("input", onLoadInput);
    $("load").addEventListener("change", () => { scheduleMap(0); runTopography(); });
    $("skin").addEventListener("change", () => { schedulePredict(); scheduleMap(0); runTopography(); });
    $("countersurface").addEventListener("change", () => { schedulePredict(); scheduleMap(0); });
    $("band-toggle").addEventListener("change", schedulePredict);
    $("map-field").addEventListener("change", drawMap);
    const canvas = $("design-map");
    canvas.addEventListener("mousemove", onMapHover);
    canvas.addEventListener("click", onMapClick);
    for (const id of ["skin-preset", "skin-method", "skin-band"]) $(id).addEventListener("change", runSkin);
    $("skin-plot").addEventListener("mousemove", onSkinHover);
    $("recording-file").addEventListener("change", runRecording);
    $("towards").addEventListener("change", runRecording);
    for (const id of ["topography-file", "topography-unit", "topography-size", "topography-detrend"]) {
      $(id).addEventListener("change", runTopography);
    }
    let pending = false;
    window.addEventListener("resize", () => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(() => { pending = false; drawMap(); });
    });
  }

  async function start() {
    $("load-value").textContent = `${loadText()} N`;
    drawMap();
    try {
      state.presets = await getJSON("/api/presets");
    } catch (exc) {
      showError("startup-error", `cannot read the presets: ${exc.message}`);
      return;
    }
    populate(state.presets);
    wire();
    await runPredict();
    runMap();
    runSkin();
  }

  document.addEventListener("DOMContentLoaded", start);
})();
