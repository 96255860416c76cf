// railwear dashboard. Plain JavaScript, no dependencies: the job list and submit form on `/`,
// the job page with live progress and server-rendered SVG charts on `/ui/jobs/{id}`, the study
// page, and measured roughness records with wear calibrations on `/ui/roughness`.
// Every API call carries the bearer token typed into the header (kept in sessionStorage).
"use strict";

const TOKEN_KEY = "railwear.token";
const TRAINS = ["freight", "regional", "ice"];
const TERMINAL = new Set(["succeeded", "failed", "cancelled"]);

function token() {
  return sessionStorage.getItem(TOKEN_KEY) || "";
}

function authHeaders(extra) {
  const h = Object.assign({}, extra || {});
  const t = token();
  if (t) h["Authorization"] = "Bearer " + t;
  return h;
}

/** A failed API call, carrying the problem+json document when there is one. */
class ApiProblem extends Error {
  constructor(status, problem) {
    super((problem && (problem.detail || problem.title)) || "HTTP " + status);
    this.status = status;
    this.problem = problem || {};
  }
}

// A read refused for load (429: this browser's rate on the costly routes; 503: the compute
// pool is full) is retried after its Retry-After until it has waited LOAD_PATIENCE_S in all;
// only then does it count as an error. A page asks for all its charts at once, and on a busy
// service (one compute slot, four waiting) the last of them may wait several rounds: four
// retries (about 5 s) gave charts up as errors on a loaded 2-core machine.
const LOAD_PATIENCE_S = 60;

async function request(path, options) {
  const opts = Object.assign({}, options || {});
  opts.headers = authHeaders(opts.headers);
  const sent = token();
  const method = (opts.method || "GET").toUpperCase();
  let res = await fetch(path, opts);
  let waited = 0;
  while (method === "GET" && (res.status === 429 || res.status === 503) &&
         res.headers.has("Retry-After") && waited < LOAD_PATIENCE_S) {
    const wait = Math.min(10, Math.max(1, Number(res.headers.get("Retry-After")) || 1));
    await new Promise((resolve) => setTimeout(resolve, wait * 1000));
    waited += wait;
    res = await fetch(path, opts);
  }
  if (!res.ok) {
    let problem = null;
    try { problem = await res.json(); } catch (_) { problem = null; }
    // A refusal of a request sent before the token was changed says nothing of the new one.
    if (res.status === 401 && sent === token()) showAuthError(problem);
    throw new ApiProblem(res.status, problem);
  }
  hideAuthError();
  return res;
}

async function getJson(path) {
  return (await request(path)).json();
}

function showAuthError(problem) {
  const el = document.getElementById("auth-error");
  if (!el) return;
  el.textContent = "The service needs an API token: " +
    ((problem && problem.detail) || "enter it in the header field.");
  el.hidden = false;
}

function hideAuthError() {
  const el = document.getElementById("auth-error");
  if (el) el.hidden = true;
}

function setupToken(onChange) {
  const input = document.getElementById("token");
  if (!input) return;
  input.value = token();
  input.addEventListener("change", () => {
    const v = input.value.trim();
    if (v) sessionStorage.setItem(TOKEN_KEY, v); else sessionStorage.removeItem(TOKEN_KEY);
    if (onChange) onChange();
  });
}

function el(tag, attrs, children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "text") e.textContent = v;
    else if (k === "class") e.className = v;
    else e.setAttribute(k, v);
  }
  for (const c of children || []) e.append(c);
  return e;
}

function statusBadge(status) {
  return el("span", { class: "status " + status, text: status });
}

function fmtPasses(p) {
  return p >= 1e4 ? p.toExponential(1) : String(Math.round(p));
}

function fmtTime(iso) {
  if (!iso) return "";
  const d = new Date(iso);
  return isNaN(d) ? iso : d.toLocaleString();
}

// ---------------------------------------------------------------------------------------------
// Job list and submit form
// ---------------------------------------------------------------------------------------------

const form = {
  // traffic[i] of the last submitted spec → the train whose share input it came from.
  trafficTrains: [],
};

function fieldInput(path) {
  // A validation problem names a JSON path of the spec; map it to the input it came from.
  let m = /^traffic\[(\d+)\]\.share$/.exec(path);
  if (m) {
    const train = form.trafficTrains[Number(m[1])];
    return train ? { input: document.getElementById("f-share-" + train), key: "share-" + train } : null;
  }
  m = /^traffic(\[\d+\].*)?$/.exec(path);
  if (m) return { input: null, key: "traffic" };
  const input = document.querySelector('[data-field="' + CSS.escape(path) + '"]');
  return input ? { input, key: path } : null;
}

function clearErrors() {
  for (const e of document.querySelectorAll(".field-error")) e.textContent = "";
  for (const i of document.querySelectorAll("[aria-invalid]")) i.removeAttribute("aria-invalid");
}

function showFieldError(path, message) {
  const target = fieldInput(path || "");
  const key = target ? target.key : "";
  const slot = document.querySelector('[data-error-for="' + CSS.escape(key) + '"]') ||
    document.getElementById("form-error");
  slot.textContent = (target ? "" : (path ? path + ": " : "")) + message;
  if (target && target.input) {
    target.input.setAttribute("aria-invalid", "true");
    target.input.focus();
  }
}

async function loadDefaults() {
  const d = await getJson("/ui/defaults.json");
  document.getElementById("f-name").value = d.name;
  document.getElementById("f-pads").value = d.track.pads;
  document.getElementById("f-damper").value = d.track.damper;
  for (const t of TRAINS) document.getElementById("f-share-" + t).value = 0;
  for (const entry of d.traffic) {
    if (typeof entry.train === "string") {
      const input = document.getElementById("f-share-" + entry.train);
      if (input) input.value = entry.share;
    }
  }
  document.getElementById("f-iterations").value = d.iterations;
  document.getElementById("f-passes").value = d.passes_per_iteration;
}

function numberOf(id) {
  const raw = document.getElementById(id).value.trim();
  // An empty or non-numeric field is sent as text so the service names it in its answer.
  if (raw === "") return null;
  const n = Number(raw);
  return Number.isFinite(n) ? n : raw;
}

function buildSpec() {
  const traffic = [];
  form.trafficTrains = [];
  for (const t of TRAINS) {
    const share = numberOf("f-share-" + t);
    if (share === 0) continue;
    traffic.push({ train: t, share });
    form.trafficTrains.push(t);
  }
  const spec = {
    name: document.getElementById("f-name").value,
    track: {
      pads: document.getElementById("f-pads").value,
      damper: document.getElementById("f-damper").value,
    },
    traffic,
    iterations: numberOf("f-iterations"),
    passes_per_iteration: numberOf("f-passes"),
  };
  return spec;
}

async function submitJob(event) {
  event.preventDefault();
  clearErrors();
  const button = document.getElementById("submit");
  const spec = buildSpec();
  if (spec.traffic.length === 0) {
    showFieldError("traffic", "give at least one train a share above 0");
    return;
  }
  button.disabled = true;
  try {
    const res = await request("/v1/jobs", {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(spec),
    });
    const job = await res.json();
    window.location.assign("/ui/jobs/" + encodeURIComponent(job.id));
  } catch (e) {
    if (e instanceof ApiProblem) {
      showFieldError(e.problem.field !== undefined ? e.problem.field : "", e.message);
    } else {
      showFieldError("", "could not reach the service: " + e.message);
    }
  } finally {
    button.disabled = false;
  }
}

function jobRow(job) {
  const p = job.progress;
  const bar = el("progress", { max: "1", value: String(p.fraction) });
  const link = el("a", { href: "/ui/jobs/" + encodeURIComponent(job.id), text: job.name });
  return el("tr", { "data-job-id": job.id, "data-status": job.status }, [
    el("td", {}, [link]),
    el("td", {}, [statusBadge(job.status)]),
    el("td", {}, [bar, el("span", { class: "muted", text: " " + p.iteration + " / " + p.iterations })]),
    el("td", { class: "muted", text: fmtTime(job.created_at) }),
  ]);
}

async function refreshJobs() {
  const errorEl = document.getElementById("jobs-error");
  try {
    const page = await getJson("/v1/jobs?limit=50");
    const body = document.querySelector("#job-table tbody");
    body.replaceChildren(...page.items.map(jobRow));
    document.getElementById("jobs-empty").hidden = page.items.length > 0;
    document.body.dataset.jobsLoaded = String(page.items.length);
    errorEl.hidden = true;
  } catch (e) {
    errorEl.textContent = "Cannot list jobs: " + e.message;
    errorEl.hidden = false;
  }
}

function jobsPage() {
  setupToken(refreshJobs);
  document.getElementById("job-form").addEventListener("submit", submitJob);
  loadDefaults().catch((e) => showFieldError("", "cannot load the defaults: " + e.message));
  refreshJobs();
  setInterval(refreshJobs, 2000);
}

// ---------------------------------------------------------------------------------------------
// Job page
// ---------------------------------------------------------------------------------------------

/**
 * Reads a Server-Sent Events stream with fetch (EventSource cannot send the Authorization
 * header). Calls onEvent(type, data, id) per event; resolves when the stream ends.
 */
async function readEvents(url, lastId, onEvent) {
  const headers = { Accept: "text/event-stream" };
  if (lastId !== null) headers["Last-Event-ID"] = String(lastId);
  const res = await request(url, { headers });
  const reader = res.body.getReader();
  const decoder = new TextDecoder();
  let buffer = "";
  for (;;) {
    const { value, done } = await reader.read();
    if (done) break;
    buffer += decoder.decode(value, { stream: true }).replace(/\r\n?/g, "\n");
    let cut;
    while ((cut = buffer.indexOf("\n\n")) >= 0) {
      const block = buffer.slice(0, cut);
      buffer = buffer.slice(cut + 2);
      let type = "message", data = [], id = null;
      for (const line of block.split("\n")) {
        if (line === "" || line.startsWith(":")) continue;
        const colon = line.indexOf(":");
        const field = colon < 0 ? line : line.slice(0, colon);
        let v = colon < 0 ? "" : line.slice(colon + 1);
        if (v.startsWith(" ")) v = v.slice(1);
        if (field === "event") type = v;
        else if (field === "data") data.push(v);
        else if (field === "id") id = v;
      }
      if (data.length) onEvent(type, data.join("\n"), id);
    }
  }
}

const job = {
  id: null,
  status: null,
  iteration: 0,
  chartsBusy: false,
  chartsAgain: false,
};

function showJob(j) {
  // Likewise a finished job never shows as running again.
  if (TERMINAL.has(job.status) && !TERMINAL.has(j.status)) return;
  job.status = j.status;
  // A job fetched after an event may answer with an older progress: never go back.
  job.iteration = Math.max(job.iteration, j.progress.iteration);
  document.title = "railwear — " + j.name;
  document.getElementById("job-name").textContent = j.name;
  const badge = document.getElementById("job-status");
  badge.textContent = j.status;
  badge.className = "status " + j.status;
  const p = j.progress;
  const passes = job.iteration === p.iteration ? p.cumulative_passes
    : job.iteration * (p.total_passes / Math.max(p.iterations, 1));
  document.getElementById("job-progress").value = p.iterations > 0 ? job.iteration / p.iterations : 0;
  document.getElementById("job-progress-text").textContent =
    "iteration " + job.iteration + " of " + p.iterations + " · " +
    fmtPasses(passes) + " of " + fmtPasses(p.total_passes) + " wheel passages";
  const err = document.getElementById("job-error");
  err.hidden = !j.error;
  err.textContent = j.error || "";
  document.getElementById("cancel").hidden = TERMINAL.has(j.status) || j.cancel_requested;
  // A run of a study is deleted with its study, never alone: link back instead.
  const study = document.getElementById("job-study");
  if (j.study_id) {
    study.hidden = false;
    const a = study.querySelector("a");
    a.href = "/ui/studies/" + j.study_id;
    a.textContent = "study " + j.study_id.slice(0, 8);
  }
  document.getElementById("delete").hidden = !TERMINAL.has(j.status) || Boolean(j.study_id);
  document.body.dataset.status = j.status;
  document.body.dataset.iteration = String(job.iteration);
}

function showSpec(spec) {
  if (!spec) return;
  const dl = document.getElementById("job-spec");
  const traffic = spec.traffic
    .map((t) => (t.label || (typeof t.train === "string" ? t.train : "custom")) + " " +
      Math.round(t.share * 100) + " %")
    .join(", ");
  const rows = [
    ["Pads", spec.track.pads],
    ["Damper", spec.track.damper.replace(/_/g, " ")],
    ["Traffic", traffic],
    ["Passages per iteration", fmtPasses(spec.passes_per_iteration)],
    ["Contact", spec.contact],
  ];
  dl.replaceChildren(...rows.flatMap(([k, v]) => [el("dt", { text: k }), el("dd", { text: String(v) })]));
}

async function loadChart(figure) {
  const plot = figure.querySelector(".plot");
  const iteration = job.iteration;
  try {
    const res = await request("/v1/jobs/" + encodeURIComponent(job.id) + "/charts/" + figure.dataset.chart);
    const text = await res.text();
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    const svg = doc.documentElement;
    if (svg.nodeName !== "svg") throw new Error("not an SVG document");
    plot.replaceChildren(document.importNode(svg, true));
    figure.dataset.iteration = String(iteration);
    figure.dataset.rendered = "1";
  } catch (e) {
    plot.replaceChildren(el("p", { class: "error", text: "Chart unavailable: " + e.message }));
    figure.dataset.rendered = "error";
  }
}

/** Reloads the live charts; calls made while a reload runs are merged into one more. */
async function refreshCharts(includeStatic) {
  if (job.chartsBusy) { job.chartsAgain = true; return; }
  job.chartsBusy = true;
  try {
    do {
      job.chartsAgain = false;
      const figures = [...document.querySelectorAll("figure.chart")]
        .filter((f) => includeStatic || f.dataset.live === "1");
      includeStatic = false;
      await Promise.all(figures.map(loadChart));
    } while (job.chartsAgain);
  } finally {
    job.chartsBusy = false;
  }
  if (TERMINAL.has(job.status)) document.body.dataset.finished = job.status;
}

async function follow() {
  let lastId = job.iteration > 0 ? job.iteration : null;
  let delay = 1000;
  while (!TERMINAL.has(job.status)) {
    try {
      await readEvents("/v1/jobs/" + encodeURIComponent(job.id) + "/events", lastId, (type, data, id) => {
        const payload = JSON.parse(data);
        if (type === "iteration") {
          lastId = Number(id);
          job.iteration = Math.max(job.iteration, payload.iteration);
          document.body.dataset.iteration = String(job.iteration);
          getJson("/v1/jobs/" + encodeURIComponent(job.id)).then(showJob).catch(() => {});
          refreshCharts(false);
          scheduleLimit();
        } else if (type === "end") {
          if (payload.deleted) { job.status = "deleted"; window.location.assign("/"); return; }
          showJob(payload);
        }
      });
      delay = 1000;
    } catch (e) {
      if (e instanceof ApiProblem && e.status === 404) return;
    }
    if (!TERMINAL.has(job.status)) {
      await new Promise((r) => setTimeout(r, delay));
      delay = Math.min(delay * 2, 15000);
    }
  }
  await refreshCharts(false);
  scheduleLimit();
}

// The ISO 3095 limit crossing of the job so far (`/v1/jobs/{id}/limit`): asked for at most
// once per LIMIT_EVERY_MS however fast iterations arrive (calls in between are merged into
// one, sent when the interval is over); hidden while unknown, and for good on a 404 (a
// service without the route, or a deleted job).
const LIMIT_EVERY_MS = 3000;
const limit = { last: 0, timer: null, gone: false };

function scheduleLimit() {
  if (limit.gone || limit.timer !== null) return;
  const wait = Math.max(0, limit.last + LIMIT_EVERY_MS - Date.now());
  limit.timer = setTimeout(() => {
    limit.timer = null;
    limit.last = Date.now();
    loadLimit();
  }, wait);
}

async function loadLimit() {
  try {
    showLimit(await getJson("/v1/jobs/" + encodeURIComponent(job.id) + "/limit"));
  } catch (e) {
    // Any other failure (the service busy, say) leaves the last answer shown until the next.
    if (e instanceof ApiProblem && e.status === 404) {
      limit.gone = true;
      showLimit(null);
    }
  }
}

/** A count at 3 significant digits with thousands separators: 2,340,000. */
function fmtCount(n) {
  return Number(n.toPrecision(3)).toLocaleString("en");
}

function fmtDays(d) {
  return d < 10 ? d.toFixed(1) : fmtCount(d);
}

function showLimit(l) {
  const p = document.getElementById("job-limit");
  if (!p) return;
  const known = l && typeof l.passes_to_limit === "number" && Number.isFinite(l.passes_to_limit);
  document.body.dataset.limit = known ? (l.extrapolated ? "extrapolated" : "reached") : "unknown";
  if (!known) {
    p.hidden = true;
    p.replaceChildren();
    return;
  }
  let text = "ISO 3095 limit after " + fmtCount(l.passes_to_limit) + " wheel passages";
  if (typeof l.days_to_limit === "number" && Number.isFinite(l.days_to_limit)) {
    text += " (≈ " + fmtDays(l.days_to_limit) + " days";
    if (typeof l.wheel_passages_per_day === "number") {
      text += " at " + fmtCount(l.wheel_passages_per_day) + " passages a day";
    }
    text += ")";
  }
  if (typeof l.band_m === "number") text += ", first in the " + l.band_m + " m band";
  const children = [el("span", { class: "limit-text", text })];
  if (l.extrapolated) {
    children.push(" ", el("span", {
      class: "tag", text: "extrapolated",
      title: "not reached yet: extrapolated at the latest growth rates",
    }));
  }
  p.replaceChildren(...children);
  p.hidden = false;
}

async function jobPage() {
  job.id = decodeURIComponent(window.location.pathname.split("/").pop());
  const base = "/v1/jobs/" + encodeURIComponent(job.id);
  document.getElementById("json-link").href = base;
  const start = async () => {
    try {
      const j = await getJson(base);
      showJob(j);
      showSpec(j.spec);
      scheduleLimit();
      await refreshCharts(true);
      if (!TERMINAL.has(j.status)) await follow();
    } catch (e) {
      const err = document.getElementById("job-error");
      err.textContent = e instanceof ApiProblem && e.status === 404 ? "No such job." : "Cannot load the job: " + e.message;
      err.hidden = false;
    }
  };
  setupToken(start);
  document.getElementById("cancel").addEventListener("click", async () => {
    try {
      showJob(await (await request(base + "/cancel", { method: "POST" })).json());
    } catch (e) {
      document.getElementById("job-error").textContent = "Cancel failed: " + e.message;
      document.getElementById("job-error").hidden = false;
    }
  });
  document.getElementById("delete").addEventListener("click", async () => {
    try {
      await request(base, { method: "DELETE" });
      window.location.assign("/");
    } catch (e) {
      document.getElementById("job-error").textContent = "Delete failed: " + e.message;
      document.getElementById("job-error").hidden = false;
    }
  });
  start();
}

// ---------------------------------------------------------------------------------------------
// Studies: list and submit form on the index page, and the study page
// ---------------------------------------------------------------------------------------------

function studyRow(s) {
  const link = el("a", { href: "/ui/studies/" + encodeURIComponent(s.id), text: s.name || s.id });
  const tr = el("tr", { "data-status": s.status }, [
    el("td", {}, [link]),
    el("td", {}, [statusBadge(s.status)]),
    el("td", { text: Math.round(100 * s.progress.fraction) + " %" }),
    el("td", { text: String(s.progress.runs) }),
    el("td", { text: fmtTime(s.created_at) }),
  ]);
  return tr;
}

async function refreshStudies() {
  const body = document.querySelector("#study-table tbody");
  if (!body) return;
  try {
    const page = await getJson("/v1/studies?limit=50");
    body.replaceChildren(...page.items.map(studyRow));
    document.getElementById("studies-empty").hidden = page.items.length > 0;
  } catch (_) {
    // The job list shows the service's problem; the study list stays as it was.
  }
}

async function submitStudy(event) {
  event.preventDefault();
  const err = document.querySelector('[data-error-for="study"]');
  err.textContent = "";
  let body;
  try {
    body = JSON.parse(document.getElementById("f-study").value);
  } catch (e) {
    err.textContent = "not JSON: " + e.message;
    return;
  }
  try {
    const res = await request("/v1/studies", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify(body),
    });
    const s = await res.json();
    window.location.assign("/ui/studies/" + encodeURIComponent(s.id));
  } catch (e) {
    const p = e instanceof ApiProblem ? e.problem : {};
    err.textContent = (p.field ? p.field + ": " : "") + e.message;
  }
}

const study = { id: "", results: null, charted: false };

// A number of a results cell at three significant digits (whole numbers from 100).
function fmtNum(v, scale) {
  const x = v * scale;
  return Math.abs(x) >= 100 ? x.toFixed(0) : x.toPrecision(3);
}

function fmtStat(stat, scale) {
  if (!stat) return "–";
  return fmtNum(stat.mean, scale) + " ± " + fmtNum(stat.sd, scale);
}

// One results cell by its column's kind (docs/studies.md): a band is the band most seeds peak
// in with their count; a deterministic value has its exact difference and no interval; a
// seeded one its mean ± sd and the paired difference from the baseline with its 95 %
// interval, `*` where it is called. Passages and days to the limit mark their extrapolated
// seeds (†k/n); the best point of the column and those tied with it are marked too.
function resultCell(r, row, m, col) {
  const [name, scale, , kind] = col;
  const lines = [];
  let delta = "";
  if (kind === "band") {
    lines.push(m.mode ? fmtNum(m.mode.value, scale) + " (" + m.mode.seeds + "/" + m.mode.of + " seeds)" : "–");
  } else if (kind === "deterministic") {
    lines.push(m.stat ? fmtNum(m.stat.mean, scale) : "–");
    if (m.difference !== null && m.stat) delta = "Δ " + fmtNum(m.difference, scale) + " (exact)";
  } else {
    lines.push(fmtStat(m.stat, scale));
    const p = m.paired;
    if (p) {
      delta = "Δ " + fmtNum(p.mean, scale)
        + (p.interval ? " [" + fmtNum(p.interval[0], scale) + ", " + fmtNum(p.interval[1], scale) + "]" : " (no interval)")
        + (p.called ? " *" : "")
        + (p.pairs < row.runs ? " (" + p.pairs + " pairs)" : "");
    }
  }
  if (m.extrapolated && m.stat) lines[0] += " †" + m.extrapolated + "/" + m.stat.n;
  const best = r.best.find((b) => b.metric === name);
  let standing = "";
  if (best && best.point === row.point) standing = "best";
  else if (best && best.tied.includes(row.point)) standing = "tied";
  if (standing) lines[0] += standing === "best" ? " ★ best" : " ≈ best";
  const children = [el("span", { class: "stat", text: lines[0] })];
  if (delta) children.push(el("span", { class: "delta" + (m.paired && m.paired.called ? " called" : ""), text: delta }));
  return el("td", {
    "data-kind": kind,
    "data-called": m.paired ? String(m.paired.called) : "",
    "data-standing": standing,
    "data-extrapolated": m.extrapolated ? String(m.extrapolated) : "",
  }, children);
}

function scaleOf(unit) {
  if (unit === "1/wheel passage") return [1e6, "10⁻⁶/passage"];
  if (unit === "wheel passages") return [1e-6, "10⁶ passages"];
  return [1, unit];
}

function showResults(r) {
  const head = document.querySelector("#results-table thead");
  const body = document.querySelector("#results-table tbody");
  const cols = r.columns.map((c) => [c[0], ...scaleOf(c[1]), c[3]]);
  head.replaceChildren(el("tr", {}, [
    el("th", { text: "point" }),
    ...r.axes.map((a) => el("th", { text: a })),
    el("th", { text: "runs" }),
    el("th", { text: "actual tuning (Hz)" }),
    ...cols.map((c) => el("th", { text: c[0] + " (" + c[2] + ")" })),
  ]));
  const shown = (v) => (typeof v === "string" ? v : JSON.stringify(v));
  // A baseline row has no axis values of its own: it is its points' track without the
  // damper, so a damper axis shows "no damper", another axis the value all its points share
  // (the pads, say), or "as the base spec" where they differ (one baseline for all).
  const settingsOf = (row) => {
    if (!row.baseline) return row.values.map(shown);
    const served = r.rows.filter((p) => p.baseline_point === row.point);
    return r.axes.map((axis, i) => {
      const vals = new Set(served.map((p) => shown(p.values[i])));
      if (/damper|tuning|absorber/.test(axis)) return "no damper";
      return vals.size === 1 ? [...vals][0] : "as the base spec";
    });
  };
  body.replaceChildren(...r.rows.map((row) => el("tr", {
    "data-point": String(row.point), class: row.baseline ? "baseline" : "",
  }, [
    el("td", { text: row.baseline ? row.point + " (baseline)" : String(row.point) }),
    ...settingsOf(row).map((v) => el("td", { text: v })),
    el("td", { text: row.succeeded + "/" + row.runs
      + (row.extrapolated_seeds ? ", " + row.extrapolated_seeds + " extrapolated" : "")
      + (row.problems.length ? " — " + row.problems.join("; ") : "") }),
    el("td", { text: row.track.absorber_natural_frequency_hz ? row.track.absorber_natural_frequency_hz.toFixed(0) : "–" }),
    ...row.metrics.map((m, i) => resultCell(r, row, m, cols[i])),
  ])));
}

async function loadStudyChart(figure, chart) {
  const plot = figure.querySelector(".plot");
  try {
    const res = await request("/v1/studies/" + encodeURIComponent(study.id) + "/charts/" + encodeURIComponent(chart));
    const doc = new DOMParser().parseFromString(await res.text(), "image/svg+xml");
    if (doc.documentElement.nodeName !== "svg") throw new Error("not an SVG document");
    plot.replaceChildren(document.importNode(doc.documentElement, true));
    figure.dataset.rendered = "1";
  } catch (e) {
    plot.replaceChildren(el("p", { class: "error", text: "Chart unavailable: " + e.message }));
    figure.dataset.rendered = "error";
  }
}

async function showStudyCharts(r) {
  const box = document.getElementById("study-charts");
  const metrics = ["peak_growth_per_pass", "final_exceedance_db", "passes_to_limit", "decay_rate_500_2000_db_per_m"]
    .filter((m) => r.columns.some((c) => c[0] === m));
  // A line chart per metric, the paired difference from the baseline for a metric that
  // varies with the seed, and with two or more axes the heat map over the first two.
  const kind = (m) => (r.columns.find((c) => c[0] === m) || [])[3];
  const charts = metrics.flatMap((m) => [
    [m, m + ".svg", m],
    ...(kind(m) === "seeded" ? [[m, m + ".difference.svg", "Δ " + m + " from the baseline (paired, 95 %)"]] : []),
    ...(r.axes.length > 1 ? [[m, m + ".heatmap.svg", m + " over " + r.axes[0] + " × " + r.axes[1]]] : []),
  ]);
  const figures = charts.map(([m, chart, caption]) => el("figure", {
    class: "chart card", "data-metric": m, "data-chart": chart,
  }, [
    el("figcaption", { text: caption }),
    el("div", { class: "plot" }),
  ]));
  box.replaceChildren(...figures);
  await Promise.all(figures.map((f) => loadStudyChart(f, f.dataset.chart)));
}

async function studyPage() {
  study.id = decodeURIComponent(window.location.pathname.split("/").pop());
  const base = "/v1/studies/" + encodeURIComponent(study.id);
  document.getElementById("study-csv").href = base + "/results?format=csv";
  document.getElementById("study-json").href = base + "/results";
  const refresh = async () => {
    try {
      const s = await getJson(base);
      document.getElementById("study-name").textContent = s.name || s.id;
      const of = document.getElementById("study-optimisation");
      if (s.links.optimisation && of) {
        of.replaceChildren("A batch of ", el("a", {
          href: "/ui/optimisations/" + encodeURIComponent(s.links.optimisation.split("/").pop()),
          text: "an optimisation",
        }), " (deleted with it).");
        of.hidden = false;
      }
      const badge = document.getElementById("study-status");
      badge.textContent = s.status;
      badge.className = "status " + s.status;
      document.body.dataset.status = s.status;
      const p = s.progress;
      document.getElementById("study-progress").value = p.fraction;
      document.getElementById("study-progress-text").textContent =
        p.iterations_done + " of " + p.iterations + " iterations, " + p.runs + " runs in " + p.jobs + " jobs";
      document.getElementById("study-cancel").hidden = TERMINAL.has(s.status);
      const r = await getJson(base + "/results");
      showResults(r);
      if (TERMINAL.has(s.status) && !study.charted) {
        study.charted = true;
        await showStudyCharts(r);
        document.body.dataset.finished = s.status;
      }
      return TERMINAL.has(s.status);
    } catch (e) {
      const err = document.getElementById("study-error");
      err.textContent = e instanceof ApiProblem && e.status === 404 ? "No such study." : "Cannot load the study: " + e.message;
      err.hidden = false;
      return true;
    }
  };
  // Live progress from the study's event stream: each `progress` event (a run stored an
  // iteration or changed state) re-reads the study and its results, one read at a time; the
  // stream ends with the study (`end`), or is reconnected with backoff if it breaks.
  let reading = false, again = false, following = false;
  const kick = async () => {
    if (reading) { again = true; return; }
    reading = true;
    try {
      do { again = false; await refresh(); } while (again);
    } finally {
      reading = false;
    }
  };
  const follow = async () => {
    if (following) return;
    following = true;
    let delay = 1000;
    try {
      while (!(await refresh())) {
        try {
          await readEvents(base + "/events", null, (type) => {
            if (type === "progress" || type === "end") kick();
          });
          delay = 1000;
        } catch (e) {
          if (e instanceof ApiProblem && e.status === 404) return;
          await new Promise((r) => setTimeout(r, delay));
          delay = Math.min(delay * 2, 15000);
        }
      }
    } finally {
      following = false;
    }
  };
  setupToken(follow);
  document.getElementById("study-cancel").addEventListener("click", async () => {
    try {
      await request(base + "/cancel", { method: "POST" });
    } catch (e) {
      document.getElementById("study-error").textContent = "Cancel failed: " + e.message;
      document.getElementById("study-error").hidden = false;
    }
  });
  follow();
}

// ---------------------------------------------------------------------------------------------
// Measured roughness records and wear calibrations (`/ui/roughness`)
// ---------------------------------------------------------------------------------------------

const rough = {
  records: [],
  // False once the service answered 404 on /v1/calibrations (it has no calibrations).
  calibrations: true,
};

function fmtFixed(v, digits, unit) {
  return typeof v === "number" && Number.isFinite(v) ? v.toFixed(digits) + (unit || "") : "–";
}

function fmtSci(v) {
  return typeof v === "number" && Number.isFinite(v) ? v.toExponential(3) : "–";
}

function fmtDb(db) {
  if (typeof db !== "number" || !Number.isFinite(db)) return "–";
  return (db > 0 ? "+" : "") + db.toFixed(1) + " dB";
}

function fmtExceedance(db) {
  const text = fmtDb(db);
  if (text === "–") return text;
  return text + (db > 0 ? " (over the limit)" : " (below it in every band)");
}

/**
 * Loads a server-rendered SVG chart into an <img>. The chart is fetched like every other API
 * request (with the bearer token, retried when refused for load) and handed to the image as a
 * data: URL, which the page's CSP allows; a newer call for the same image wins.
 */
async function showChartImage(img, errorEl, path) {
  img.dataset.path = path;
  img.dataset.rendered = "";
  img.removeAttribute("src");
  errorEl.hidden = true;
  try {
    const blob = await (await request(path)).blob();
    if (!blob.type.startsWith("image/svg+xml")) throw new Error("not an SVG image");
    const url = await new Promise((resolve, reject) => {
      const reader = new FileReader();
      reader.onload = () => resolve(reader.result);
      reader.onerror = () => reject(reader.error || new Error("cannot read the chart"));
      reader.readAsDataURL(blob);
    });
    if (img.dataset.path !== path) return;
    await new Promise((resolve, reject) => {
      img.onload = resolve;
      img.onerror = () => reject(new Error("the image does not decode"));
      img.src = url;
    });
    if (img.dataset.path === path) img.dataset.rendered = "1";
  } catch (e) {
    if (img.dataset.path !== path) return;
    errorEl.textContent = "Chart unavailable: " + e.message;
    errorEl.hidden = false;
    img.dataset.rendered = "error";
  }
}

/** Shows a refusal in a form's problem box: where (line and column, or the field), and what. */
function showProblem(id, e) {
  const box = document.getElementById(id);
  const p = e instanceof ApiProblem ? e.problem : {};
  let where = "";
  let detail = e instanceof ApiProblem ? e.message : "could not reach the service: " + e.message;
  if (typeof p.line === "number" && typeof p.column === "number") {
    where = "Line " + p.line + ", column " + p.column;
    // The detail starts with the same place; say it once.
    detail = detail.replace(/^line \d+, column \d+: /, "");
  } else if (p.field) {
    where = p.field;
    // Mark the input the field names (`between.days` is the traffic input, say).
    const form = box.closest("form");
    const input = form && form.querySelector('[data-field="' + CSS.escape(p.field.split(/[.[]/)[0]) + '"]');
    if (input) input.setAttribute("aria-invalid", "true");
  }
  box.querySelector(".where").textContent = where;
  box.querySelector(".where").hidden = where === "";
  box.querySelector(".detail").textContent = detail;
  box.hidden = false;
  if (p.line !== undefined) box.dataset.line = String(p.line);
  if (p.column !== undefined) box.dataset.column = String(p.column);
}

function hideProblem(id) {
  const box = document.getElementById(id);
  const form = box.closest("form");
  if (form) for (const i of form.querySelectorAll("[aria-invalid]")) i.removeAttribute("aria-invalid");
  box.hidden = true;
  delete box.dataset.line;
  delete box.dataset.column;
}

function localProblem(id, message) {
  showProblem(id, new ApiProblem(0, { detail: message }));
}

function setBusy(button, note, busy) {
  button.disabled = busy;
  document.getElementById(note).hidden = !busy;
  button.closest("section").setAttribute("aria-busy", String(busy));
}

function showRecord(r) {
  const view = document.getElementById("record-view");
  document.getElementById("record-title").textContent = "Record: " + r.name;
  const rows = [
    ["Name", r.name],
    ["Id", el("code", { class: "id", text: r.id })],
    ["Length", fmtFixed(r.length_m, 3, " m")],
    ["Samples", String(r.samples)],
    ["Step", fmtFixed(r.dx_m * 1000, 3, " mm")],
    ["Max. exceedance of the ISO 3095 limit", fmtExceedance(r.max_exceedance_db)],
    ["Stored", fmtTime(r.created_at)],
  ];
  document.getElementById("record-facts").replaceChildren(...rows.flatMap(([k, v]) => [
    el("dt", { text: k }),
    el("dd", { "data-fact": k }, [v]),
  ]));
  view.dataset.recordId = r.id;
  view.hidden = false;
  document.body.dataset.recordId = r.id;
  showChartImage(document.getElementById("record-chart"),
    document.getElementById("record-chart-error"), r.links.chart);
}

async function openRecord(id) {
  try {
    showRecord(await getJson("/v1/roughness/" + encodeURIComponent(id)));
  } catch (e) {
    const err = document.getElementById("records-error");
    err.textContent = "Cannot load the record: " + e.message;
    err.hidden = false;
  }
}

async function deleteRecord(id) {
  const err = document.getElementById("records-error");
  try {
    await request("/v1/roughness/" + encodeURIComponent(id), { method: "DELETE" });
    const view = document.getElementById("record-view");
    if (view.dataset.recordId === id) {
      view.hidden = true;
      delete view.dataset.recordId;
      delete document.body.dataset.recordId;
    }
  } catch (e) {
    err.textContent = "Delete failed: " + e.message;
    err.hidden = false;
  }
  await refreshRecords();
}

function recordRow(r) {
  const chart = el("a", { href: r.links.chart, class: "chart-link", text: "chart" });
  chart.addEventListener("click", (event) => {
    // Shown on this page, where the request carries the token.
    event.preventDefault();
    openRecord(r.id);
  });
  const remove = el("button", { type: "button", class: "danger small", text: "Delete" });
  remove.addEventListener("click", () => deleteRecord(r.id));
  return el("tr", { "data-record-id": r.id }, [
    el("td", { text: r.name }),
    el("td", {}, [el("code", { class: "id", text: r.id })]),
    el("td", { class: "num", text: fmtFixed(r.length_m, 2, " m") }),
    el("td", { class: "num", "data-col": "samples", text: String(r.samples) }),
    el("td", { class: "num", text: fmtDb(r.max_exceedance_db) }),
    el("td", { class: "muted", text: fmtTime(r.created_at) }),
    el("td", { class: "row-actions" }, [chart, " ", remove]),
  ]);
}

/** Fills a record <select>, keeping its choice while that record is still listed. */
function fillRecordSelect(select, records, fallback) {
  const keep = select.value;
  select.replaceChildren(el("option", { value: "", text: "— choose a record —" }),
    ...records.map((r) => el("option", { value: r.id, text: r.name + " · " + fmtTime(r.created_at) })));
  if (records.some((r) => r.id === keep)) select.value = keep;
  else if (fallback) select.value = fallback.id;
}

async function refreshRecords() {
  const err = document.getElementById("records-error");
  try {
    const page = await getJson("/v1/roughness?limit=100");
    rough.records = page.items;
    document.querySelector("#record-table tbody").replaceChildren(...page.items.map(recordRow));
    document.getElementById("records-empty").hidden = page.items.length > 0;
    err.hidden = true;
    if (page.next_cursor) {
      err.textContent = "Only the 100 newest records are listed.";
      err.hidden = false;
    }
    // Newest first: the default pair is the older record before, the newer after.
    const items = page.items;
    fillRecordSelect(document.getElementById("c-before"), items, items.length > 1 ? items[1] : null);
    fillRecordSelect(document.getElementById("c-after"), items, items.length > 1 ? items[0] : null);
    document.body.dataset.recordsLoaded = String(items.length);
  } catch (e) {
    err.textContent = "Cannot list records: " + e.message;
    err.hidden = false;
  }
}

async function uploadRecord(event) {
  event.preventDefault();
  hideProblem("upload-error");
  const input = document.getElementById("r-file");
  const file = input.files && input.files[0];
  if (!file) {
    localProblem("upload-error", "choose a record file first");
    return;
  }
  const name = document.getElementById("r-name").value.trim() || file.name.replace(/\.[^.]*$/, "");
  const button = document.getElementById("upload");
  setBusy(button, "upload-busy", true);
  try {
    const res = await request("/v1/roughness?name=" + encodeURIComponent(name), {
      method: "POST",
      headers: { "Content-Type": "text/csv" },
      body: file,
    });
    showRecord(await res.json());
    await refreshRecords();
  } catch (e) {
    showProblem("upload-error", e);
  } finally {
    setBusy(button, "upload-busy", false);
  }
}

function recordLabel(id) {
  const r = rough.records.find((x) => x.id === id);
  return r ? r.name + " (" + id + ")" : id;
}

function showCalibration(c) {
  document.getElementById("cal-view-title").textContent = "Calibration: " + (c.name || c.id);
  const interval = Array.isArray(c.interval_95_kg_per_n_m) && c.interval_95_kg_per_n_m.length === 2
    ? " (95 %: " + fmtSci(c.interval_95_kg_per_n_m[0]) + " … " + fmtSci(c.interval_95_kg_per_n_m[1]) + ")"
    : "";
  const ratio = typeof c.coefficient_kg_per_n_m === "number" && typeof c.reference_coefficient_kg_per_n_m === "number" &&
    c.reference_coefficient_kg_per_n_m !== 0
    ? " — " + (c.coefficient_kg_per_n_m / c.reference_coefficient_kg_per_n_m).toPrecision(3) + " × the reference"
    : "";
  const rows = [
    ["Id", el("code", { class: "id", text: c.id })],
    ["Before", recordLabel(c.before)],
    ["After", recordLabel(c.after)],
    ["Wheel passages between", typeof c.wheel_passages === "number" ? fmtCount(c.wheel_passages) : "–"],
    ["Mode", c.mode || "–"],
    ["Seeds", Array.isArray(c.seeds) ? c.seeds.join(", ") : "–"],
    ["Wear coefficient K", fmtSci(c.coefficient_kg_per_n_m) + " kg/(N·m)" + interval],
    ["Reference K", fmtSci(c.reference_coefficient_kg_per_n_m) + " kg/(N·m)" + ratio],
    ["R²", fmtFixed(c.r_squared, 3)],
    ["RMS residual", fmtFixed(c.rms_residual_db, 2, " dB")],
  ];
  document.getElementById("cal-facts").replaceChildren(...rows.flatMap(([k, v]) => [
    el("dt", { text: k }),
    el("dd", { "data-fact": k }, [v]),
  ]));
  document.getElementById("cal-note").textContent = c.per_train || "";
  const bands = Array.isArray(c.bands) ? c.bands : [];
  document.querySelector("#band-table tbody").replaceChildren(...bands.map((b) => el("tr", {}, [
    el("td", { class: "num", text: String(b.wavelength_m) }),
    el("td", { class: "num", text: fmtFixed(b.measured_growth_db, 2) }),
    el("td", { class: "num", text: fmtFixed(b.predicted_growth_db, 2) }),
    el("td", { class: "num", text: fmtFixed(b.residual_db, 2) }),
  ])));
  const view = document.getElementById("cal-view");
  view.dataset.calibrationId = c.id;
  view.hidden = false;
  document.body.dataset.calibrationId = c.id;
  const chart = (c.links && c.links.chart) || "/v1/calibrations/" + encodeURIComponent(c.id) + "/chart.svg";
  showChartImage(document.getElementById("cal-chart"), document.getElementById("cal-chart-error"), chart);
}

function calibrationsUnavailable() {
  rough.calibrations = false;
  document.getElementById("cal-form").hidden = true;
  document.getElementById("cal-unavailable").hidden = false;
  document.getElementById("cals-card").hidden = true;
  document.getElementById("cal-view").hidden = true;
  document.body.dataset.calibrations = "unavailable";
}

async function openCalibration(id) {
  try {
    showCalibration(await getJson("/v1/calibrations/" + encodeURIComponent(id)));
  } catch (e) {
    const err = document.getElementById("cals-error");
    err.textContent = "Cannot load the calibration: " + e.message;
    err.hidden = false;
  }
}

async function deleteCalibration(id) {
  const err = document.getElementById("cals-error");
  try {
    await request("/v1/calibrations/" + encodeURIComponent(id), { method: "DELETE" });
    const view = document.getElementById("cal-view");
    if (view.dataset.calibrationId === id) view.hidden = true;
  } catch (e) {
    err.textContent = "Delete failed: " + e.message;
    err.hidden = false;
  }
  await refreshCalibrations();
}

function calibrationRow(c) {
  const show = el("button", { type: "button", class: "small", text: "Show" });
  show.addEventListener("click", () => openCalibration(c.id));
  const remove = el("button", { type: "button", class: "danger small", text: "Delete" });
  remove.addEventListener("click", () => deleteCalibration(c.id));
  return el("tr", { "data-calibration-id": c.id }, [
    el("td", { text: c.name || c.id }),
    el("td", { class: "num", text: fmtSci(c.coefficient_kg_per_n_m) }),
    el("td", { class: "num", text: fmtFixed(c.r_squared, 3) }),
    el("td", { class: "num", text: typeof c.wheel_passages === "number" ? fmtCount(c.wheel_passages) : "–" }),
    el("td", { class: "muted", text: fmtTime(c.created_at) }),
    el("td", { class: "row-actions" }, [show, " ", remove]),
  ]);
}

async function refreshCalibrations() {
  if (!rough.calibrations) return;
  const err = document.getElementById("cals-error");
  try {
    const page = await getJson("/v1/calibrations?limit=50");
    document.querySelector("#cal-table tbody").replaceChildren(...page.items.map(calibrationRow));
    document.getElementById("cals-empty").hidden = page.items.length > 0;
    err.hidden = true;
    document.body.dataset.calibrations = String(page.items.length);
  } catch (e) {
    if (e instanceof ApiProblem && e.status === 404) {
      calibrationsUnavailable();
      return;
    }
    err.textContent = "Cannot list calibrations: " + e.message;
    err.hidden = false;
  }
}

/** The calibration request of the form, or null after showing what is wrong in it. */
function calibrationRequest() {
  const before = document.getElementById("c-before").value;
  const after = document.getElementById("c-after").value;
  if (!before || !after) {
    localProblem("cal-error", "choose the record before and the record after");
    return null;
  }
  const body = { before, after, between: { [document.getElementById("c-unit").value]: numberOf("c-between") } };
  const name = document.getElementById("c-name").value.trim();
  if (name) body.name = name;
  const mode = document.getElementById("c-mode").value;
  if (mode) body.mode = mode;
  const seeds = document.getElementById("c-seeds").value.trim();
  if (seeds) {
    const list = seeds.split(/[\s,]+/).filter((s) => s !== "");
    if (!list.every((s) => /^-?\d+$/.test(s))) {
      localProblem("cal-error", "seeds: whole numbers separated by commas");
      return null;
    }
    body.seeds = list.map(Number);
  }
  const spec = document.getElementById("c-spec").value.trim();
  if (spec) {
    try {
      body.spec = JSON.parse(spec);
    } catch (e) {
      localProblem("cal-error", "job spec: not JSON: " + e.message);
      return null;
    }
  }
  return body;
}

async function submitCalibration(event) {
  event.preventDefault();
  hideProblem("cal-error");
  const body = calibrationRequest();
  if (!body) return;
  const button = document.getElementById("calibrate");
  setBusy(button, "cal-busy", true);
  document.body.dataset.calibrating = "1";
  try {
    const res = await request("/v1/calibrations", {
      method: "POST",
      headers: { "Content-Type": "application/json" },
      body: JSON.stringify(body),
    });
    showCalibration(await res.json());
    await refreshCalibrations();
  } catch (e) {
    showProblem("cal-error", e);
    // A 404 may be a record gone, or a service without calibrations: the list tells which.
    if (e instanceof ApiProblem && e.status === 404) await refreshCalibrations();
  } finally {
    setBusy(button, "cal-busy", false);
    delete document.body.dataset.calibrating;
  }
}

function roughnessPage() {
  const refresh = () => Promise.all([refreshRecords(), refreshCalibrations()]);
  setupToken(refresh);
  document.getElementById("upload-form").addEventListener("submit", uploadRecord);
  document.getElementById("cal-form").addEventListener("submit", submitCalibration);
  refresh();
}

// ---------------------------------------------------------------------------------------------
// Optimisations (`/` list and form, `/ui/optimisations/{id}`)
// ---------------------------------------------------------------------------------------------

// An objective value in its display unit: growth rates in 10⁻⁶ per wheel passage.
function fmtObjective(v, unit) {
  if (typeof v !== "number") return "–";
  return unit === "1/wheel passage" ? (v * 1e6).toPrecision(4) + "e-6" : v.toPrecision(4);
}

function fmtPoint(names, values) {
  return names.map((n, i) => n + " = " + (Number.isInteger(values[i]) ? values[i] : values[i].toPrecision(5))).join(", ");
}

function optimisationRow(o) {
  const link = el("a", { href: "/ui/optimisations/" + encodeURIComponent(o.id), text: o.name || o.id });
  return el("tr", { "data-status": o.status }, [
    el("td", {}, [link]),
    el("td", {}, [statusBadge(o.status)]),
    el("td", { text: o.progress.evaluations + " / " + o.progress.budget }),
    el("td", { text: o.best ? fmtObjective(o.best.objective, o.objective_unit) : "–" }),
    el("td", { text: fmtTime(o.created_at) }),
  ]);
}

async function refreshOptimisations() {
  const body = document.querySelector("#optimisation-table tbody");
  if (!body) return;
  try {
    const page = await getJson("/v1/optimisations?limit=50");
    body.replaceChildren(...page.items.map(optimisationRow));
    document.getElementById("optimisations-empty").hidden = page.items.length > 0;
  } catch (_) {
    // The job list shows the service's problem.
  }
}

async function submitOptimisation(event) {
  event.preventDefault();
  const err = document.querySelector('[data-error-for="optimisation"]');
  err.textContent = "";
  let body;
  try {
    body = JSON.parse(document.getElementById("f-optimisation").value);
  } catch (e) {
    err.textContent = "not JSON: " + e.message;
    return;
  }
  try {
    const res = await request("/v1/optimisations", {
      method: "POST",
      headers: { "content-type": "application/json" },
      body: JSON.stringify(body),
    });
    const o = await res.json();
    window.location.assign("/ui/optimisations/" + encodeURIComponent(o.id));
  } catch (e) {
    const p = e instanceof ApiProblem ? e.problem : {};
    err.textContent = (p.field ? p.field + ": " : "") + e.message;
  }
}

const optimisation = { id: "", shown: -1, charts: null };

function showEvaluations(o) {
  const table = document.getElementById("evaluations-table");
  const head = el("tr", {}, [
    el("th", { text: "#" }),
    el("th", { text: "gen." }),
    ...o.variables.map((v) => el("th", { text: v })),
    el("th", { text: o.objective + " (" + o.objective_unit + ")" }),
    el("th", { text: "feasible" }),
    el("th", { text: "note" }),
  ]);
  table.tHead.replaceChildren(head);
  const best = o.best ? o.best.index : -1;
  const rows = (o.evaluations || []).map((e) => el("tr", {
    "data-index": String(e.index), class: e.index === best ? "best" : "",
  }, [
    el("td", { text: String(e.index + 1) + (e.index === best ? " ★" : "") }),
    el("td", { text: String(e.generation) }),
    ...e.variables.map((x) => el("td", { text: Number.isInteger(x) ? String(x) : x.toPrecision(5) })),
    el("td", { text: fmtObjective(e.objective, o.objective_unit) }),
    el("td", { text: e.feasible ? "yes" : "no" }),
    el("td", { text: e.problem || "" }),
  ]));
  table.tBodies[0].replaceChildren(...rows);
}

async function loadOptimisationChart(figure) {
  const plot = figure.querySelector(".plot");
  try {
    const res = await request("/v1/optimisations/" + encodeURIComponent(optimisation.id) + "/charts/" + encodeURIComponent(figure.dataset.chart));
    const doc = new DOMParser().parseFromString(await res.text(), "image/svg+xml");
    if (doc.documentElement.nodeName !== "svg") throw new Error("not an SVG document");
    plot.replaceChildren(document.importNode(doc.documentElement, true));
    figure.dataset.rendered = String(optimisation.shown);
  } catch (e) {
    plot.replaceChildren(el("p", { class: "error", text: "Chart unavailable: " + e.message }));
    figure.dataset.rendered = "error";
  }
}

async function showOptimisationCharts(o) {
  const box = document.getElementById("opt-charts");
  if (!optimisation.charts) {
    const charts = [["convergence.svg", "Convergence: each evaluation's objective and the best feasible so far"],
      ...o.variables.map((v, i) => ["variable-" + i + ".svg", o.objective + " against " + v])];
    optimisation.charts = charts.map(([chart, caption]) => el("figure", { class: "chart card", "data-chart": chart }, [
      el("figcaption", { text: caption }),
      el("div", { class: "plot" }),
    ]));
    box.replaceChildren(...optimisation.charts);
  }
  await Promise.all(optimisation.charts.map(loadOptimisationChart));
}

async function optimisationPage() {
  optimisation.id = decodeURIComponent(window.location.pathname.split("/").pop());
  const base = "/v1/optimisations/" + encodeURIComponent(optimisation.id);
  document.getElementById("opt-json").href = base + "/result";
  document.getElementById("opt-csv").href = base + "/result?format=csv";
  // Polls the optimisation every two seconds until it has finished; the table and the charts
  // are redrawn whenever an evaluation was added (and once more at the end).
  const refresh = async () => {
    try {
      const o = await getJson(base);
      document.getElementById("opt-name").textContent = o.name || o.id;
      const badge = document.getElementById("opt-status");
      badge.textContent = o.status;
      badge.className = "status " + o.status;
      const p = o.progress;
      document.getElementById("opt-progress").value = p.fraction;
      document.getElementById("opt-progress-text").textContent =
        p.evaluations + " of at most " + p.budget + " evaluations, " + o.seeds.length + " seeds each, " + p.batches + " batches (" + o.algorithm + ")";
      document.getElementById("opt-batch-text").textContent = p.batch
        ? "Batch running: " + p.batch.iterations_done + " of " + p.batch.iterations + " iterations stored" : "";
      document.getElementById("opt-best").textContent = o.best
        ? "Best feasible so far (evaluation " + (o.best.index + 1) + "): " + fmtPoint(o.variables, o.best.variables) +
          " → " + o.objective + " = " + fmtObjective(o.best.objective, o.objective_unit) + " " + o.objective_unit
        : "No feasible point yet.";
      document.getElementById("opt-cancel").hidden = TERMINAL.has(o.status);
      if (o.error) {
        const err = document.getElementById("opt-error");
        err.textContent = o.error;
        err.hidden = false;
      }
      const n = p.evaluations;
      const finished = TERMINAL.has(o.status);
      if (n !== optimisation.shown || (finished && document.body.dataset.finished !== o.status)) {
        optimisation.shown = n;
        showEvaluations(o);
        document.body.dataset.evaluations = String(n);
        await showOptimisationCharts(o);
      }
      document.body.dataset.status = o.status;
      if (finished) document.body.dataset.finished = o.status;
      return finished;
    } catch (e) {
      if (e instanceof ApiProblem && e.status === 404) {
        const err = document.getElementById("opt-error");
        err.textContent = "No such optimisation.";
        err.hidden = false;
        return true;
      }
      return false;
    }
  };
  let timer = null;
  const tick = async () => {
    timer = null;
    if (!(await refresh())) timer = setTimeout(tick, 2000);
  };
  setupToken(() => { if (timer !== null) clearTimeout(timer); tick(); });
  document.getElementById("opt-cancel").addEventListener("click", async () => {
    try {
      await request(base + "/cancel", { method: "POST" });
    } catch (e) {
      document.getElementById("opt-error").textContent = "Cancel failed: " + e.message;
      document.getElementById("opt-error").hidden = false;
    }
  });
  tick();
}

document.addEventListener("DOMContentLoaded", () => {
  if (document.body.dataset.page === "jobs") {
    jobsPage();
    document.getElementById("study-form").addEventListener("submit", submitStudy);
    refreshStudies();
    setInterval(refreshStudies, 2000);
    document.getElementById("optimisation-form").addEventListener("submit", submitOptimisation);
    refreshOptimisations();
    setInterval(refreshOptimisations, 2000);
  } else if (document.body.dataset.page === "job") jobPage();
  else if (document.body.dataset.page === "optimisation") optimisationPage();
  else if (document.body.dataset.page === "study") studyPage();
  else if (document.body.dataset.page === "roughness") roughnessPage();
});
