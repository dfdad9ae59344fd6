// Builds the report page from window.SHADECHECK_REPORT (the JSON report), SHADECHECK_LOBES and
// SHADECHECK_IMAGES (written by report/html_report.cpp). Charts are Vega-Lite specs.
"use strict";

const report = window.SHADECHECK_REPORT;
const lobes = window.SHADECHECK_LOBES || [];
const images = window.SHADECHECK_IMAGES || [];
const trade = window.SHADECHECK_TRADE || null;  // the speed/accuracy trade document, if given
const severity = { PASS: 0, XFAIL: 1, XPASS: 2, FAIL: 3, ERROR: 4 };

function element(tag, attributes, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes || {})) e.setAttribute(k, v);
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

function anchor(model) { return "model-" + model.replace(/[^a-zA-Z0-9-]/g, "_"); }

function number(v) {
  if (typeof v === "string") return v;
  if (v === 0) return "0";
  const a = Math.abs(v);
  return a >= 1e-3 && a < 1e5 ? v.toPrecision(4) : v.toExponential(3);
}

const charts = [];  // [container, spec], embedded after the DOM is built
function chart(spec) {
  const div = element("div", { class: "chart" });
  charts.push([div, spec]);
  return div;
}

function header() {
  const m = report;
  document.getElementById("meta").textContent =
    `${m.createdAt} · tier ${m.tier} · seed ${m.seed} · shard ${m.shard} · ${m.build.compiler} ` +
    `(${m.build.buildType}) · commit ${m.build.commit} · ${m.machine.cpu}, ${m.machine.hardwareThreads} threads` +
    (m.machine.isa ? `, instruction set ${m.machine.isa} (the CPU allows ${m.machine.nativeIsa})` : "") + " · " +
    `${number(m.wallSeconds)} s`;
  const s = m.summary;
  document.getElementById("counts").textContent =
    `${s.total} results: ${s.pass} pass, ${s.expectedFailure} expected failures, ${s.unexpectedPass} unexpected ` +
    `passes, ${s.fail} failures, ${s.error} errors.`;
}

function summaryTable() {
  const validators = [...new Set(report.results.map(r => r.validator))].sort();
  const cells = new Map();
  for (const r of report.results) {
    const key = r.model + "\u0000" + r.validator;
    const old = cells.get(key);
    if (!old || severity[r.verdict] > severity[old]) cells.set(key, r.verdict);
  }
  const models = [...new Set(report.results.map(r => r.model))];
  const table = element("table", { id: "summary-grid" });
  table.append(element("tr", {}, element("th", {}, "model"), ...validators.map(v => element("th", {}, v))));
  for (const model of models) {
    const row = element("tr", {}, element("th", {}, element("a", { href: "#" + anchor(model) }, model)));
    for (const v of validators) {
      const verdict = cells.get(model + "\u0000" + v);
      const td = element("td", { class: "verdict" + (verdict ? " v-" + verdict : "") });
      if (verdict) td.append(element("a", { href: "#" + anchor(model) }, verdict));
      row.append(td);
    }
    table.append(row);
  }
  document.getElementById("summary-table").append(table);
}

function polarLobeChart(modelLobes) {
  const values = [];
  for (const slice of modelLobes.slices) {
    const peak = Math.max(...slice.f, 1e-300);
    slice.thetaOutDegrees.forEach((t, i) => {
      const r = slice.f[i] / peak;
      const a = t * Math.PI / 180;
      values.push({ x: r * Math.sin(a), y: r * Math.cos(a), order: i, incidence: `θi = ${slice.thetaIncidentDegrees}°` });
    });
  }
  return chart({
    $schema: "https://vega.github.io/schema/vega-lite/v5.json",
    title: `lobe in the plane of incidence (${modelLobes.preset}), f normalised per curve`,
    width: 300, height: 160, data: { values },
    mark: { type: "line", strokeWidth: 1.5 },
    encoding: {
      x: { field: "x", type: "quantitative", scale: { domain: [-1, 1] }, title: "toward wi ← → mirror side" },
      y: { field: "y", type: "quantitative", scale: { domain: [0, 1] }, title: "normal" },
      order: { field: "order" }, color: { field: "incidence", type: "nominal" }
    }
  });
}

function curveChart(name, entries) {
  const values = [];
  let hasBand = false;
  for (const { preset, validator, curve } of entries) {
    curve.x.forEach((x, i) => {
      const y = curve.y[i];
      if (typeof x !== "number" || typeof y !== "number") return;
      const row = { x, y, series: `${preset} (${validator})` };
      if (curve.lower && curve.lower.length) { row.lower = curve.lower[i]; row.upper = curve.upper[i]; hasBand = true; }
      values.push(row);
    });
  }
  const first = entries[0].curve;
  const encoding = {
    x: { field: "x", type: "quantitative", title: first.xLabel },
    color: { field: "series", type: "nominal", title: "preset" }
  };
  const layers = [{ mark: { type: "line", point: values.length < 60 }, encoding: { ...encoding, y: { field: "y", type: "quantitative", title: first.yLabel } } }];
  if (hasBand) layers.unshift({ mark: { type: "area", opacity: 0.2 }, encoding: { ...encoding, y: { field: "lower", type: "quantitative" }, y2: { field: "upper" } } });
  return chart({ $schema: "https://vega.github.io/schema/vega-lite/v5.json", title: name, width: 300, height: 160, data: { values }, layer: layers });
}

function resultsTable(results) {
  const table = element("table", {});
  table.append(element("tr", {}, ...["preset", "validator", "verdict", "figure", "threshold", "precision", "worst case", "reproduce"].map(h => element("th", {}, h))));
  for (const r of results) {
    table.append(element("tr", {},
      element("td", {}, r.preset), element("td", {}, r.validator),
      element("td", { class: "v-" + r.verdict }, r.verdict),
      element("td", {}, `${r.figureName} = ${number(r.figure)}`), element("td", {}, r.thresholdText),
      element("td", {}, r.precision || "float64"),
      element("td", {}, r.worst.what + (r.message ? " " + r.message : "")),
      element("td", {}, element("code", {}, r.reproduce))));
  }
  return table;
}

function modelSections() {
  const container = document.getElementById("models");
  container.append(element("h2", {}, "Models"));
  const byModel = new Map();
  for (const r of report.results) {
    if (!byModel.has(r.model)) byModel.set(r.model, []);
    byModel.get(r.model).push(r);
  }
  for (const [model, results] of byModel) {
    const section = element("section", { class: "model", id: anchor(model) }, element("h3", {}, model));
    const chartBox = element("div", { class: "charts" });
    const modelLobes = lobes.find(l => l.model === model);
    if (modelLobes) chartBox.append(polarLobeChart(modelLobes));
    const curves = new Map();
    for (const r of results)
      for (const c of r.curves) {
        if (!curves.has(c.name)) curves.set(c.name, []);
        curves.get(c.name).push({ preset: r.preset, validator: r.validator, curve: c });
      }
    for (const [name, entries] of curves) chartBox.append(curveChart(name, entries));
    section.append(chartBox);
    section.append(element("details", {}, element("summary", {}, `${results.length} results`), resultsTable(results)));
    container.append(section);
  }
}

function imageSections() {
  if (!images.length) return;
  const container = document.getElementById("images");
  container.append(element("h2", {}, "Reference scenes"));
  const groups = new Map();
  for (const img of images) {
    if (!groups.has(img.group)) groups.set(img.group, []);
    groups.get(img.group).push(img);
  }
  for (const [group, list] of groups) {
    const row = element("div", { class: "images" });
    for (const img of list) row.append(element("figure", {}, element("img", { src: img.file, alt: `${group}: ${img.caption}` }), element("figcaption", {}, img.caption)));
    container.append(element("h3", {}, group), row);
  }
}

// One scatter per trade axis: time (x) against error (y), both logarithmic, the Pareto front as a
// step line through its variants in time order. An error of 0 cannot sit on a log axis: it is drawn
// at a tenth of the axis's smallest non-zero error, and the tooltip says so.
function tradeChart(axis) {
  const numeric = axis.variants.filter(v => typeof v.error === "number" && typeof v.timeNs === "number" && v.timeNs > 0);
  const positive = numeric.map(v => v.error).filter(e => e > 0);
  const floor = positive.length ? Math.min(...positive) / 10 : 1e-16;
  const values = numeric.map(v => ({
    variant: v.name, time: v.timeNs, plotted: v.error > 0 ? v.error : floor,
    error: v.error > 0 ? number(v.error) : "0 (drawn at " + number(floor) + ")",
    status: v.onFront ? "Pareto front" : "dominated by " + v.dominatedBy,
    front: v.onFront ? "on the front" : "dominated"
  }));
  const front = values.filter(v => v.front === "on the front").sort((a, b) => a.time - b.time);
  const x = { field: "time", type: "quantitative", scale: { type: "log" }, title: axis.timeUnit };
  const y = { field: "plotted", type: "quantitative", scale: { type: "log" }, title: "error" };
  return chart({
    $schema: "https://vega.github.io/schema/vega-lite/v5.json", title: { text: axis.name, subtitle: axis.description.slice(0, 90) },
    width: 340, height: 200,
    layer: [
      { data: { values: front }, mark: { type: "line", interpolate: "step-after", color: "#888", strokeDash: [4, 3] }, encoding: { x, y } },
      { data: { values }, mark: { type: "point", filled: true, size: 70 },
        encoding: { x, y, color: { field: "front", type: "nominal", title: null, scale: { domain: ["on the front", "dominated"], range: ["#1b7837", "#c51b7d"] } },
                    shape: { field: "front", type: "nominal", title: null },
                    tooltip: [{ field: "variant" }, { field: "error" }, { field: "time", title: axis.timeUnit, format: ".4g" }, { field: "status" }] } }
    ]
  });
}

function tradeSection() {
  if (!trade || !trade.axes || !trade.axes.length) return;
  const container = document.getElementById("trade");
  container.append(element("h2", {}, "Speed and accuracy"),
    element("p", {}, `${trade.axes.length} axes, ${trade.size} run of ${trade.createdAt || "?"} on ${(trade.machine || {}).cpu || "?"}, ` +
      `${trade.threads} threads, denormals ${trade.denormals}. Each point is a variant; the dashed line is the Pareto front ` +
      `(variants no other beats in both error and time); a dominated variant is never worth it.`));
  const box = element("div", { class: "charts" });
  for (const axis of trade.axes) box.append(tradeChart(axis));
  container.append(box);
  const table = element("table", {});
  table.append(element("tr", {}, ...["axis", "variant", "error", "time", "Pareto"].map(h => element("th", {}, h))));
  for (const axis of trade.axes)
    for (const v of axis.variants)
      table.append(element("tr", {}, element("td", {}, axis.name), element("td", {}, v.name), element("td", {}, number(v.error)),
        element("td", {}, `${number(v.timeNs)} ${axis.timeUnit}`), element("td", {}, v.onFront ? "front" : "dominated by " + v.dominatedBy)));
  container.append(element("details", {}, element("summary", {}, "the trade table"), table));
}

header();
summaryTable();
imageSections();
tradeSection();
modelSections();
window.SHADECHECK_CHARTS_RENDERED = Promise.all(charts.map(([div, spec]) => vegaEmbed(div, spec, { actions: false, renderer: "svg" })))
  .then(() => { document.body.dataset.charts = String(charts.length); });
