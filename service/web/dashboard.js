// The radreg dashboard: the service's own JSON (/api/estimate, /api/health, /api/history),
// drawn by hand in SVG. It asks for what is new every second (/api/history?after=N) and holds no
// request open, so that a browser's idle detection (and a headless test) sees the page settle;
// programs that want a push use the event stream, /api/events. It asks nothing of any other
// host.
"use strict";

const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"];
const SVG = "http://www.w3.org/2000/svg";
let history = [];

// Angles to three decimals (degrees), ranges to one (metres), the rest as they come.
function format(key, v) {
  if (v === null || v === undefined) return "—";
  if (key.endsWith("_deg")) return v.toFixed(3);
  if (key.endsWith("_m")) return v.toFixed(1);
  if (key === "range_gain") return (v * 1e6).toFixed(1) + " ppm";
  if (key.endsWith("_s")) return (v * 1e3).toFixed(1) + " ms";
  return v.toPrecision(4);
}
// The applied/observable name of a component key ("azimuth_deg" -> "azimuth").
function nameOf(key, names) {
  if (key in names) return key;
  const stripped = key.replace(/_(m|deg|s|hpa|k)$/, "");
  return stripped in names ? stripped : key;
}
function el(tag, attrs, text) {
  const e = tag.startsWith("svg:") ? document.createElementNS(SVG, tag.slice(4)) : document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function drawStatus(health) {
  const badge = document.getElementById("status");
  badge.textContent = health.status;
  badge.className = "badge " + health.status;
  const list = document.getElementById("alarms");
  list.replaceChildren();
  const serious = (health.problems || []).filter(p => !p.reason.endsWith("not observable yet") || health.status !== "ok");
  if (serious.length === 0) list.append(el("li", { class: "none" }, "none"));
  for (const p of serious) list.append(el("li", {}, (p.radar ? p.radar + ": " : "network: ") + p.reason));
}

function drawEstimate(doc) {
  const table = document.getElementById("estimate");
  const keys = [];
  for (const r of doc.radars) for (const k of Object.keys(r.estimate)) if (!keys.includes(k)) keys.push(k);
  const head = el("tr");
  head.append(el("th", {}, "radar"));
  for (const k of keys) head.append(el("th", {}, k));
  head.append(el("th", {}, "applied"));
  table.tHead.replaceChildren(head);
  const body = table.tBodies[0];
  body.replaceChildren();
  for (const r of doc.radars) {
    const row = el("tr", { "data-radar": r.id });
    row.append(el("td", {}, r.id));
    // A reference radar is declared bias-free: nothing of it is estimated.
    const reference = Array.isArray(r.estimated) && r.estimated.length === 0;
    let applied = [];
    for (const k of keys) {
      if (!(k in r.estimate)) { row.append(el("td", {}, "")); continue; }
      const v = r.estimate[k], s = r.sigma[k];
      const cell = el("td", { "data-key": k }, v === null ? "not observable" : format(k, v) + " ± " + format(k, s));
      const name = nameOf(k, r.applied);
      cell.className = reference ? "" : r.applied[name] ? "yes" : "no";
      if (r.applied[name]) applied.push(name);
      row.append(cell);
    }
    row.append(el("td", {}, reference ? "reference" : applied.length ? applied.join(", ") : "none"));
    body.append(row);
  }
  document.getElementById("clock").textContent =
    "report time " + (doc.time_s !== undefined && doc.time_s !== null ? doc.time_s.toFixed(1) + " s" : "—") +
    " · published " + new Date(doc.published_unix_s * 1000).toISOString().slice(11, 19) + " UTC";
}

function chart(title, points) {
  const w = 300, h = 120, pad = 4;
  const box = el("div", { class: "chart" });
  box.append(el("h3", {}, title));
  const svg = el("svg:svg", { viewBox: `0 0 ${w} ${h}` });
  box.append(svg);
  const ok = points.filter(p => p.v !== null);
  if (ok.length === 0) return box;
  const t0 = ok[0].t, t1 = Math.max(ok[ok.length - 1].t, t0 + 1e-9);
  let lo = Infinity, hi = -Infinity;
  for (const p of ok) {
    const s = p.s === null ? 0 : p.s;
    lo = Math.min(lo, p.v - s, p.a); hi = Math.max(hi, p.v + s, p.a);
  }
  if (hi - lo < 1e-12) { hi += 1; lo -= 1; }
  const x = t => pad + (w - 2 * pad) * (t - t0) / (t1 - t0);
  const y = v => h - pad - (h - 2 * pad) * (v - lo) / (hi - lo);
  const band = ok.map(p => `${x(p.t)},${y(p.v + (p.s || 0))}`).concat(
    ok.slice().reverse().map(p => `${x(p.t)},${y(p.v - (p.s || 0))}`));
  svg.append(el("svg:polygon", { points: band.join(" "), fill: "#1f77b433" }));
  svg.append(el("svg:polyline", { points: ok.map(p => `${x(p.t)},${y(p.v)}`).join(" "), fill: "none", stroke: "#1f77b4", "stroke-width": 1.5 }));
  svg.append(el("svg:polyline", { points: ok.map(p => `${x(p.t)},${y(p.a)}`).join(" "), fill: "none", stroke: "#333", "stroke-dasharray": "4 3" }));
  if (lo < 0 && hi > 0) svg.append(el("svg:line", { x1: 0, x2: w, y1: y(0), y2: y(0), stroke: "#bbb" }));
  const last = ok[ok.length - 1];
  svg.append(el("svg:text", { x: w - pad, y: 12, "text-anchor": "end", "font-size": 10 }, format(title.split(" ")[1], last.v)));
  return box;
}

function drawCharts() {
  const charts = document.getElementById("charts");
  charts.replaceChildren();
  if (history.length === 0) return;
  const latest = history[history.length - 1];
  for (const r of latest.radars) {
    for (const k of Object.keys(r.estimate)) {
      const points = [];
      for (const h of history) {
        const hr = h.radars.find(q => q.id === r.id);
        if (!hr || !(k in hr.estimate)) continue;
        const v = hr.estimate[k];
        const applied = hr.applied[nameOf(k, hr.applied)];
        points.push({ t: h.time_s, v: v, s: hr.sigma[k], a: applied && v !== null ? v : 0 });
      }
      charts.append(chart(r.id + " " + k, points));
    }
  }
}

function drawMap(geometry) {
  const svg = document.getElementById("map");
  svg.replaceChildren();
  if (!geometry || !geometry.radars.length) return;
  let lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
  for (const r of geometry.radars) for (let i = 0; i < 2; ++i) {
    lo[i] = Math.min(lo[i], r.position_m[i] - r.max_range_m); hi[i] = Math.max(hi[i], r.position_m[i] + r.max_range_m);
  }
  const span = Math.max(hi[0] - lo[0], hi[1] - lo[1]);
  const sx = e => 10 + 480 * (e - lo[0]) / span, sy = n => 490 - 480 * (n - lo[1]) / span;
  geometry.radars.forEach((r, i) => {
    svg.append(el("svg:circle", { cx: sx(r.position_m[0]), cy: sy(r.position_m[1]), r: 480 * r.max_range_m / span,
      fill: "none", stroke: COLOURS[i % COLOURS.length], "stroke-opacity": 0.35 }));
  });
  (geometry.plots_m || []).forEach((p, j) => {
    const c = COLOURS[geometry.plots_radar[j] % COLOURS.length];
    svg.append(el("svg:circle", { cx: sx(p[0]), cy: sy(p[1]), r: 1.2, fill: c }));
  });
  geometry.radars.forEach((r, i) => {
    const x = sx(r.position_m[0]), y = sy(r.position_m[1]);
    svg.append(el("svg:path", { d: `M${x},${y - 7} L${x - 6},${y + 5} L${x + 6},${y + 5} Z`, fill: COLOURS[i % COLOURS.length], stroke: "#000" }));
    svg.append(el("svg:text", { x: x + 8, y: y - 6, "font-size": 12, class: "site" }, r.id));
  });
}

// Every count of the intake, nested ones under their path ("asterix plots_rejected.no_height").
function flatCounts(prefix, obj, rows) {
  for (const [k, v] of Object.entries(obj || {})) {
    if (typeof v === "number") rows.push([prefix + k, v]);
    else if (v && typeof v === "object" && !Array.isArray(v)) flatCounts(prefix + k + ".", v, rows);
  }
}

function drawIntake(doc) {
  const body = document.getElementById("intake").tBodies[0];
  body.replaceChildren();
  const rows = [];
  flatCounts("udp ", doc.intake.udp, rows);
  flatCounts("asterix ", doc.intake.asterix, rows);
  flatCounts("reorder ", doc.intake.reorder, rows);
  const reports = Object.assign({}, doc.intake);
  for (const k of ["udp", "asterix", "reorder"]) delete reports[k];
  flatCounts("reports ", reports, rows);
  for (const [k, v] of rows) {
    const row = el("tr");
    row.append(el("td", {}, k), el("td", { "data-count": k }, String(v)));
    body.append(row);
  }
}

async function refresh() {
  const [doc, health] = await Promise.all([
    fetch("api/estimate").then(r => r.json()),
    fetch("api/health").then(r => r.json())]);
  drawStatus(health);
  drawEstimate(doc);
  drawMap(doc.geometry);
  drawIntake(doc);
  drawCharts();
  document.body.dataset.ready = "1";
}

const POLL_MS = 1000;

async function poll() {
  try {
    const after = history.length ? history[history.length - 1].seq : -1;
    const entries = await fetch("api/history?after=" + after).then(r => r.json());
    if (entries.length) {
      history.push(...entries);
      await refresh();
    }
  } catch (e) {
    document.getElementById("status").textContent = "service unreachable";
    document.getElementById("status").className = "badge degraded";
  }
  setTimeout(poll, POLL_MS);
}

async function start() {
  history = await fetch("api/history").then(r => r.json());
  await refresh();
  setTimeout(poll, POLL_MS);
}
start();
