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

// ---------------------------------------------------------------------------------------------
// Numbers and names: every number on the pages is written by `fmt`, every metric and spec
// field is named by `names` (the service's table, the one its charts use).
// ---------------------------------------------------------------------------------------------

const SUPERSCRIPT = { "-": "⁻", "0": "⁰", "1": "¹", "2": "²", "3": "³", "4": "⁴", "5": "⁵", "6": "⁶", "7": "⁷", "8": "⁸", "9": "⁹" };
const numberFormats = new Map();

/** Intl.NumberFormat in English (grouped thousands, "-" never before a zero), cached. */
function numberFormat(options) {
  const key = JSON.stringify(options);
  if (!numberFormats.has(key)) {
    numberFormats.set(key, new Intl.NumberFormat("en", Object.assign({ signDisplay: "negative" }, options)));
  }
  return numberFormats.get(key);
}

const isNum = (v) => typeof v === "number" && Number.isFinite(v);

const fmt = {
  /** `digits` significant digits, whole numbers from 10^digits: 1.23, 0.0456, 1,212, 116,000. */
  num(v, digits) {
    if (!isNum(v)) return "–";
    const d = digits || 3;
    if (Math.abs(v) >= 10 ** d) return numberFormat({ maximumFractionDigits: 0 }).format(v);
    if (Math.abs(v) > 0 && Math.abs(v) < 1e-3) return fmt.sci(v, d);
    return numberFormat({ maximumSignificantDigits: d }).format(v);
  },
  /** A count at three significant digits: 40,000 · 2,340,000 · 7. */
  count(n) {
    if (!isNum(n)) return "–";
    return numberFormat({ maximumFractionDigits: 0 }).format(Number(n.toPrecision(3)));
  },
  /** A whole number, grouped: 4,680. */
  int(n) {
    return isNum(n) ? numberFormat({ maximumFractionDigits: 0 }).format(n) : "–";
  },
  /** Exactly `decimals` decimals: 5.46. */
  fixed(v, decimals) {
    return isNum(v) ? numberFormat({ minimumFractionDigits: decimals, maximumFractionDigits: decimals }).format(v) : "–";
  },
  /** Scientific, as people write it: 1.23 × 10⁻¹³ (never 1.23e-13). */
  sci(v, digits) {
    if (!isNum(v)) return "–";
    if (v === 0) return "0";
    const [raw, e] = v.toExponential((digits || 3) - 1).split("e");
    const m = raw.includes(".") ? raw.replace(/0+$/, "").replace(/\.$/, "") : raw;
    const exp = String(Number(e)).replace(/./g, (c) => SUPERSCRIPT[c] || c);
    return m + " × 10" + exp;
  },
  /** A level in dB with its sign: +1.2 dB, -3.4 dB. */
  db(v) {
    if (!isNum(v)) return "–";
    const t = fmt.fixed(v, 1);
    return (v > 0 && t !== "0.0" ? "+" : "") + t + " dB";
  },
  /** A whole share in per cent: 44 %. */
  percent(share) {
    return isNum(share) ? numberFormat({ maximumFractionDigits: 0 }).format(share * 100) + " %" : "–";
  },
  /** "1 iteration", "3 iterations", "40,000 wheel passages" (the plural by adding "s"). */
  plural(n, noun, text) {
    return (text !== undefined ? text : fmt.int(n)) + " " + noun + (n === 1 ? "" : "s");
  },
  time(iso) {
    if (!iso) return "";
    const d = new Date(iso);
    return isNaN(d) ? iso : d.toLocaleString("en-GB", { dateStyle: "medium", timeStyle: "short" });
  },
};

// The names of metrics and spec fields with their units (`/ui/labels.json`: the service's one
// table, which titles its charts too), loaded once per page before anything is drawn.
const names = { metrics: {}, fields: {} };

async function loadNames() {
  try {
    const n = await getJson("/ui/labels.json");
    names.metrics = n.metrics || {};
    names.fields = n.fields || {};
  } catch (_) {
    // Without the table the fields are named from their paths below.
  }
}

/** A path's last part without its unit suffix, as words: "sleeper spacing". */
function words(id) {
  return String(id).replace(/_(hz|kg|m|n|db|pa|n_per_m|n_s_per_m)$/, "").replace(/[._]/g, " ");
}

/** A label inside a sentence: "absorber tuning", but "ISO 3095 exceedance" kept. */
function inSentence(t) {
  return t && !/^[A-Z]{2}/.test(t) ? t[0].toLowerCase() + t.slice(1) : t;
}

function capitalised(t) {
  return t ? t[0].toUpperCase() + t.slice(1) : t;
}

/** A spec field: { label, unit }; a list index is matched as its first entry's field. */
function fieldInfo(path) {
  const f = names.fields[path] || names.fields[String(path).replace(/\[\d+\]/g, "[0]")];
  if (f) return f;
  const last = String(path).split(".").pop();
  const unit = (/_hz$/.test(last) && "Hz") || (/_kg$/.test(last) && "kg") || (/_m$/.test(last) && "m") || "";
  return { label: capitalised(words(last)), unit };
}

/** A metric (or a per-train column `name.train`): { label, unit as shown, scale }. */
function metricInfo(name) {
  const [base, train] = String(name).split(/\.(.*)/s);
  const m = names.metrics[base];
  if (!m) return { label: capitalised(words(name)), unit: "", scale: 1 };
  return { label: m.label + (train ? ", " + train : ""), unit: m.display_unit, scale: m.scale };
}

const withUnit = (label, unit) => (unit ? label + " (" + unit + ")" : label);

/** "Absorber tuning (Hz)". */
function fieldHead(path) {
  const f = fieldInfo(path);
  return withUnit(f.label, f.unit);
}

/** "Peak growth rate (10⁻⁶ per wheel passage)". */
function metricHead(name) {
  const m = metricInfo(name);
  return withUnit(m.label, m.unit);
}

/** A metric's value in the unit it is shown in, without the unit: 1.23. */
function metricValue(name, v, digits) {
  return fmt.num(isNum(v) ? v * metricInfo(name).scale : v, digits);
}

/** A value and its unit as read: "5.46 dB/m", "4.52 × 10⁻⁶ per wheel passage". */
function valueWithUnit(text, unit) {
  if (!unit || text === "–") return text;
  return text + (/^10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]/.test(unit) ? " × " : " ") + unit;
}

/** A metric's value with the unit it is shown in. */
function metricWithUnit(name, v, digits) {
  return valueWithUnit(metricValue(name, v, digits), metricInfo(name).unit);
}

/** A field's value as read: "1,211.6 Hz", "lumped mass"; null (a field left to its default,
 * like the tuning of a damper with its own constants) "default". */
function fieldValue(path, v) {
  if (v === null || v === undefined) return "default";
  if (isNum(v)) {
    const unit = fieldInfo(path).unit;
    return fmt.num(v, 5) + (unit ? " " + unit : "");
  }
  if (typeof v === "string") return v.replace(/_/g, " ");
  return JSON.stringify(v);
}

/** "Absorber tuning 1,211.6 Hz". */
function fieldSetting(path, v) {
  return fieldInfo(path).label + " " + fieldValue(path, v);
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

/**
 * A problem's message as shown beside the field it names: without the field's own path in
 * front ("iterations: must be …" → "must be …"), and a spec path it then starts with named as
 * the form names it ("track.tuning_hz: …" → "Absorber tuning: …").
 */
function besideField(field, message) {
  let shown = message;
  if (field && shown.startsWith(field + ": ")) shown = shown.slice(field.length + 2);
  return shown.replace(/^([a-z][\w.[\]]*): /, (_, path) => fieldInfo(path).label + ": ");
}

function showFieldError(path, message) {
  const target = fieldInput(path || "");
  const key = target ? target.key : "";
  const slot = document.querySelector('[data-error-for="' + CSS.escape(key) + '"]') ||
    document.getElementById("form-error");
  slot.textContent = target ? besideField(path, message) : (path ? path + ": " : "") + message;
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
  document.getElementById("f-tuning").value = isNum(d.track.tuning_hz) ? d.track.tuning_hz : "";
  // Empty is the default (the reference temperature, shown as the placeholder).
  document.getElementById("f-temperature").value = "";
  if (isNum(d.track.elastomer_temperature_c)) {
    document.getElementById("f-temperature").placeholder = String(d.track.elastomer_temperature_c);
  }
  showTuning();
}

/** The tuning field is there for the dampers that have one tuning (not "none", not the
 * two-frequency damper, which has two of its own). */
function tunedDamper(damper) {
  return damper !== "none" && damper !== "two_frequency";
}

function showTuning() {
  const damper = document.getElementById("f-damper").value;
  document.getElementById("tuning-field").hidden = !tunedDamper(damper);
  // Every damper has an elastomer whose temperature matters; no damper, none.
  document.getElementById("temperature-field").hidden = damper === "none";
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
  // An empty tuning keeps the damper's own; a tuning of no damper is not sent.
  const tuning = numberOf("f-tuning");
  if (tunedDamper(spec.track.damper) && tuning !== null) spec.track.tuning_hz = tuning;
  // An empty temperature keeps the reference (20 °C); without a damper it is not sent.
  const temperature = numberOf("f-temperature");
  if (spec.track.damper !== "none" && temperature !== null) spec.track.elastomer_temperature_c = temperature;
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

// What the index page knows of the studies and optimisations, for the jobs' "Part of" column
// and the batch names: study id → { name, optimisation id }, optimisation id → { name, studies }.
const parents = { studies: new Map(), optimisations: new Map(), jobs: [] };

/** Whether the study `s` of an optimisation is its comparison with the spec's baseline (a
 * `set` baseline, a point without axis values: the undamped track, say) rather than a batch of
 * its search (whose first point is the baseline of its Δ). */
function isComparison(s) {
  return Array.isArray(s.points) && s.points.some((p) => p.baseline && p.values.length === 0);
}

/** The title of the optimisation `opt`'s study `s`: "Batch 2 of “NAME”" (counting the batches
 * among `studies`, the optimisation's studies in order, known ones by id in `known`), or
 * "Baseline comparison of “NAME”". */
function batchTitle(s, optName, studies, known) {
  if (isComparison(s)) return "Baseline comparison of “" + optName + "”";
  const batches = studies.filter((id) => !(known.has(id) && isComparison(known.get(id))));
  const k = batches.indexOf(s.id);
  return "Batch " + (k >= 0 ? k + 1 + " " : "") + "of “" + optName + "”";
}

/** The optimisation id a study is a batch of, or null. */
function optimisationOf(s) {
  return s.links && s.links.optimisation ? s.links.optimisation.split("/").pop() : null;
}

/** The name a study is listed under: its own, or its place in its optimisation (its batches
 * numbered in the order they were created, among the listed studies). */
function studyTitle(s) {
  const optId = optimisationOf(s);
  if (!optId) return s.name || s.id;
  const opt = parents.optimisations.get(optId);
  const siblings = [...parents.studies.values()]
    .filter((x) => optimisationOf(x) === optId)
    .sort((a, b) => String(a.created_at).localeCompare(String(b.created_at)))
    .map((x) => x.id);
  return batchTitle(s, opt ? opt.name : s.name, siblings, parents.studies);
}

/** The studies of the optimisation `optId` by id (from the newest 100 studies). */
async function studiesOf(optId) {
  const page = await getJson("/v1/studies?limit=100");
  return new Map(page.items
    .filter((x) => x.links && x.links.optimisation && x.links.optimisation.split("/").pop() === optId)
    .map((x) => [x.id, x]));
}

function jobRow(job) {
  const p = job.progress;
  const bar = el("progress", { max: "1", value: String(p.fraction) });
  // A run of a study is named by its point and seed (the engine's "NAME #POINT seed SEED";
  // its study is in the next column).
  const run = job.study_id ? / #(\d+) seed (\d+)$/.exec(job.name) : null;
  const link = el("a", { href: "/ui/jobs/" + encodeURIComponent(job.id), text: run ? "point " + run[1] + ", seed " + run[2] : job.name });
  let parent = el("span", { class: "muted", text: "–" });
  if (job.study_id) {
    const st = parents.studies.get(job.study_id);
    parent = el("a", { href: "/ui/studies/" + encodeURIComponent(job.study_id), text: st ? studyTitle(st) : "a study" });
  }
  return el("tr", { "data-job-id": job.id, "data-status": job.status }, [
    el("td", {}, [link]),
    el("td", { class: "parent" }, [parent]),
    el("td", {}, [statusBadge(job.status)]),
    el("td", {}, [bar, el("span", { class: "muted", text: " " + fmt.int(p.iteration) + " of " + fmt.int(p.iterations) })]),
    el("td", { class: "muted wide-only", text: fmt.time(job.created_at) }),
  ]);
}

/** Redraws the job list under the chosen filter (jobs alone, runs of studies, or all). */
function showJobs() {
  const filter = document.getElementById("job-filter").value;
  const all = parents.jobs;
  const runs = all.filter((j) => j.study_id);
  const shown = filter === "all" ? all : filter === "runs" ? runs : all.filter((j) => !j.study_id);
  document.querySelector("#job-table tbody").replaceChildren(...shown.map(jobRow));
  const options = document.getElementById("job-filter").options;
  options[0].textContent = "jobs submitted alone (" + (all.length - runs.length) + ")";
  options[1].textContent = "runs of studies and optimisations (" + runs.length + ")";
  options[2].textContent = "all jobs (" + all.length + ")";
  const empty = document.getElementById("jobs-empty");
  empty.hidden = shown.length > 0;
  document.getElementById("job-table").hidden = shown.length === 0;
  empty.textContent = all.length === 0 ? "No jobs yet." : "None of the listed jobs is shown under this filter.";
  document.body.dataset.jobsShown = String(shown.length);
}

async function refreshJobs() {
  const errorEl = document.getElementById("jobs-error");
  try {
    const page = await getJson("/v1/jobs?limit=50");
    parents.jobs = page.items;
    showJobs();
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
  document.getElementById("job-filter").addEventListener("change", showJobs);
  document.getElementById("f-damper").addEventListener("change", showTuning);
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
  studyName: null,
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
  if (!job.studyName) {
    document.title = "railwear — " + j.name;
    document.getElementById("job-name").textContent = j.name;
  }
  const badge = document.getElementById("job-status");
  badge.textContent = j.status;
  badge.className = "status " + j.status;
  const p = j.progress;
  const passes = job.iteration === p.iteration ? p.cumulative_passes
    : job.iteration * (p.total_passes / Math.max(p.iterations, 1));
  document.getElementById("job-progress").value = p.iterations > 0 ? job.iteration / p.iterations : 0;
  document.getElementById("job-progress-text").textContent =
    "iteration " + fmt.int(job.iteration) + " of " + fmt.int(p.iterations) + " · " +
    fmt.count(passes) + " of " + fmt.count(p.total_passes) + " wheel passages";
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
    if (!job.studyName) a.textContent = "its study";
  }
  document.getElementById("delete").hidden = !TERMINAL.has(j.status) || Boolean(j.study_id);
  document.body.dataset.status = j.status;
  document.body.dataset.iteration = String(job.iteration);
}

function showSpec(spec) {
  if (!spec) return;
  const dl = document.getElementById("job-spec");
  const traffic = spec.traffic
    .map((t) => (t.label || (typeof t.train === "string" ? t.train : "custom")) + " " + fmt.percent(t.share))
    .join(", ");
  const track = spec.track;
  const rows = [
    [fieldInfo("track.pads").label, track.pads],
    [fieldInfo("track.damper").label, track.damper.replace(/_/g, " ")],
  ];
  if (track.damper !== "none" && track.damper !== "two_frequency") {
    rows.push([fieldHead("track.tuning_hz"), isNum(track.tuning_hz) ? fmt.num(track.tuning_hz, 5)
      : "the damper's own (canonical constants)"]);
  } else if (track.damper === "two_frequency" && track.two_frequency && Array.isArray(track.two_frequency.tunings_hz)) {
    rows.push(["Absorber tunings (Hz)", track.two_frequency.tunings_hz.map((f) => fmt.num(f, 5)).join(" and ")]);
  }
  if (track.damper !== "none") {
    // A job stored before the field existed ran at the reference temperature, 20 °C.
    rows.push([fieldHead("track.elastomer_temperature_c"), isNum(track.elastomer_temperature_c)
      ? fmt.num(track.elastomer_temperature_c, 4) : "20 (the reference)"]);
  }
  rows.push(
    [fieldInfo("traffic").label, traffic],
    [fieldInfo("iterations").label, fmt.int(spec.iterations)],
    [fieldInfo("passes_per_iteration").label, fmt.count(spec.passes_per_iteration)],
    [fieldInfo("initial_roughness.seed").label, spec.initial_roughness && spec.initial_roughness.seed !== undefined
      ? String(spec.initial_roughness.seed) : "–"],
    [fieldInfo("contact").label, String(spec.contact).replace(/_/g, " ")],
  );
  dl.replaceChildren(...rows.flatMap(([k, v]) => [el("dt", { text: k }), el("dd", { "data-spec": k, text: String(v) })]));
}

/** A run of a study is titled by its study and its point's settings (read from its own spec
 * at the study's axis paths) with its seed, not by the engine's "#0 seed 1". */
async function titleStudyRun(j) {
  let s;
  try { s = await getJson("/v1/studies/" + encodeURIComponent(j.study_id)); } catch (_) { return; }
  const axes = s.spec && Array.isArray(s.spec.axes) ? s.spec.axes.map((a) => a.path) : [];
  const m = / #(\d+) seed (\d+)$/.exec(j.name);
  const point = m ? s.points.find((p) => p.index === Number(m[1])) : null;
  let what;
  if (point && point.baseline && point.values.length !== axes.length) what = "baseline";
  else if (point) what = pointText(axes, point.values);
  else what = j.name;
  let studyName = s.name || s.id;
  const optId = optimisationOf(s);
  if (optId) {
    try {
      const o = await getJson("/v1/optimisations/" + encodeURIComponent(optId));
      const ids = (o.links.studies || []).map((u) => u.split("/").pop());
      studyName = batchTitle(s, o.name || o.id, ids, await studiesOf(optId));
    } catch (_) { /* its own name */ }
  }
  const title = (s.name || "study") + " · " + what + (m ? " · seed " + m[2] : "");
  job.studyName = studyName;
  document.getElementById("job-name").textContent = title;
  document.title = "railwear — " + title;
  const a = document.querySelector("#job-study a");
  a.textContent = (optId ? inSentence(job.studyName) : "the study “" + job.studyName + "”") + (m ? " (point " + m[1] + ")" : "");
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

function fmtDays(d) {
  return d < 10 ? fmt.fixed(d, 1) : fmt.count(d);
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
  let text = "ISO 3095 limit after " + fmt.count(l.passes_to_limit) + " wheel passages";
  if (typeof l.days_to_limit === "number" && Number.isFinite(l.days_to_limit)) {
    text += " (≈ " + fmtDays(l.days_to_limit) + " days";
    if (typeof l.wheel_passages_per_day === "number") {
      text += " at " + fmt.count(l.wheel_passages_per_day) + " passages a day";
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
      document.querySelector("section.charts").hidden = false;
      showJob(j);
      showSpec(j.spec);
      if (j.study_id) titleStudyRun(j);
      scheduleLimit();
      await refreshCharts(true);
      if (!TERMINAL.has(j.status)) await follow();
    } catch (e) {
      const err = document.getElementById("job-error");
      const gone = e instanceof ApiProblem && e.status === 404;
      err.textContent = gone ? "No job has this id: it was deleted, or the link is wrong." : "Cannot load the job: " + e.message;
      err.hidden = false;
      // Nothing to draw or follow: no "loading" badge, no empty charts.
      const badge = document.getElementById("job-status");
      badge.textContent = gone ? "not found" : "unavailable";
      badge.className = "status failed";
      document.getElementById("job-name").textContent = gone ? "Job not found" : "Job unavailable";
      document.getElementById("job-progress").hidden = true;
      document.querySelector("section.charts").hidden = true;
      document.body.dataset.status = gone ? "missing" : "error";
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
  const link = el("a", { href: "/ui/studies/" + encodeURIComponent(s.id), text: studyTitle(s) });
  const tr = el("tr", { "data-status": s.status, "data-study-id": s.id }, [
    el("td", {}, [link]),
    el("td", {}, [statusBadge(s.status)]),
    el("td", { class: "num", text: fmt.percent(s.progress.fraction) }),
    el("td", { class: "num", text: fmt.int(s.progress.runs) }),
    el("td", { class: "muted wide-only", text: fmt.time(s.created_at) }),
  ]);
  return tr;
}

/** Redraws the study list and the jobs' "Part of" column from what is known. */
function showStudies() {
  const items = [...parents.studies.values()];
  document.querySelector("#study-table tbody").replaceChildren(...items.map(studyRow));
  document.getElementById("studies-empty").hidden = items.length > 0;
  document.getElementById("study-table").hidden = items.length === 0;
  showJobs();
}

async function refreshStudies() {
  const body = document.querySelector("#study-table tbody");
  if (!body) return;
  try {
    const page = await getJson("/v1/studies?limit=50");
    parents.studies = new Map(page.items.map((s) => [s.id, s]));
    showStudies();
  } catch (_) {
    // The job list shows the service's problem; the study list stays as it was.
  }
}

// ---------------------------------------------------------------------------------------------
// Guided study and optimisation forms: their fields build the JSON shown (and editable) in the
// form's JSON box, and submitting sends that JSON. A refusal (the 422 problem+json names the
// field) is shown beside the guided field whose `data-field` is the longest prefix of the
// problem's field, or beside the JSON box when the JSON was edited by hand or no field is its.
// ---------------------------------------------------------------------------------------------

const guided = {};

function valueOf(id) {
  return document.getElementById(id).value;
}

/** A list typed as "600, 800, 1000": numbers where they are numbers, the rest as text. */
function listOf(id) {
  return valueOf(id).split(/[,;\s]+/).filter((t) => t !== "").map((t) => (Number.isFinite(Number(t)) ? Number(t) : t));
}

/**
 * The robust input of the guided form with id prefix `x` ("s" or "o"), or null when none of its
 * fields is filled in. Temperatures are "T:w" pairs (a bare "T" weighs 1); a pair that is not
 * two numbers is sent as typed, so the service names it.
 */
function robustOf(x) {
  const temps = valueOf(x + "-temperatures").split(/[,;]+/).map((t) => t.trim()).filter((t) => t !== "");
  const stiffness = numberOf(x + "-stiffness-tolerance");
  const mass = numberOf(x + "-mass-tolerance");
  const samples = numberOf(x + "-samples");
  if (temps.length === 0 && stiffness === null && mass === null && samples === null) return null;
  const robust = {};
  if (temps.length > 0) {
    robust.temperatures = temps.map((t) => {
      const [a, b] = t.split(":").map((v) => v.trim());
      const num = (v) => (v !== undefined && v !== "" && Number.isFinite(Number(v)) ? Number(v) : v);
      return { temperature_c: num(a), weight: b === undefined ? 1 : num(b) };
    });
  }
  const tolerances = {};
  if (stiffness !== null) tolerances.elastomer_stiffness = { uniform: { plus_minus: stiffness } };
  if (mass !== null) tolerances.absorber_mass = { uniform: { plus_minus: mass } };
  if (Object.keys(tolerances).length > 0) robust.tolerances = tolerances;
  if (samples !== null) robust.samples = samples;
  const statistic = valueOf(x + "-statistic");
  robust.statistic = statistic === "q90" ? { quantile: 0.9 } : statistic;
  return robust;
}

function buildStudy() {
  const study = {
    name: valueOf("s-name"),
    base: {
      track: { damper: valueOf("s-damper"), pads: valueOf("s-pads") },
      iterations: numberOf("s-iterations"),
      passes_per_iteration: numberOf("s-passes"),
    },
    axes: [{ path: valueOf("s-axis"), values: listOf("s-values") }],
    seeds: numberOf("s-seeds"),
  };
  const baseline = valueOf("s-baseline");
  if (baseline === "undamped") study.baseline = { set: { "track.damper": "none", "track.tuning_hz": null } };
  else if (baseline === "first") study.baseline = { point: 0 };
  const robust = robustOf("s");
  if (robust) study.robust = robust;
  return study;
}

function buildOptimisation() {
  const o = {
    name: valueOf("o-name"),
    base: {
      track: { damper: valueOf("o-damper"), pads: valueOf("o-pads") },
      iterations: numberOf("o-iterations"),
      passes_per_iteration: numberOf("o-passes"),
    },
    variables: [{ path: valueOf("o-variable"), min: numberOf("o-min"), max: numberOf("o-max") }],
    objective: { metric: valueOf("o-objective") },
    seeds: numberOf("o-seeds"),
    budget: numberOf("o-budget"),
  };
  if (valueOf("o-direction")) o.objective.direction = valueOf("o-direction");
  const c = valueOf("o-constraint");
  if (c) {
    const constraint = { metric: c };
    if (numberOf("o-cmin") !== null) constraint.min = numberOf("o-cmin");
    if (numberOf("o-cmax") !== null) constraint.max = numberOf("o-cmax");
    o.constraints = [constraint];
  }
  if (document.getElementById("o-baseline").checked) {
    o.baseline = { set: { "track.damper": "none", "track.tuning_hz": null } };
  }
  const robust = robustOf("o");
  if (robust) o.robust = robust;
  return o;
}

/** Fills a select with `entries` ([value, text]), keeping `keep` chosen when it is one. */
function fillSelect(select, entries, keep) {
  select.replaceChildren(...entries.map(([v, t]) => el("option", { value: v, text: t })));
  if (entries.some(([v]) => v === keep)) select.value = keep;
}

/** The fields a study may vary and an optimisation search: the numeric ones of the table. */
function numericFields() {
  return Object.entries(names.fields)
    .filter(([p, f]) => f.numeric && p !== "initial_roughness.seed")
    .map(([p]) => [p, fieldHead(p)])
    .sort((a, b) => a[1].localeCompare(b[1]));
}

/**
 * The metrics the guided optimisation form's objective or constraint may name: every metric
 * of one value, and each per-train one (a train's pass-by noise, its pinned–pinned band) for
 * every train of the form's traffic, the default mix (`name.train`). The day-level ones need
 * trains per day, which that traffic does not give: the JSON editor below takes them.
 */
function guidedMetrics() {
  const out = [];
  for (const [n, m] of Object.entries(names.metrics)) {
    if (m.needs_days) continue;
    if (m.per_train) {
      for (const t of TRAINS) out.push([n + "." + t, metricHead(n + "." + t)]);
    } else {
      out.push([n, metricHead(n)]);
    }
  }
  return out;
}

/** The unit labels of the guided fields follow the field or metric chosen. */
function showGuidedUnits() {
  const unit = (u) => (u ? " (" + u + ")" : "");
  document.getElementById("s-values-label").textContent = "Values" + unit(fieldInfo(valueOf("s-axis")).unit) + ", comma-separated";
  const v = fieldInfo(valueOf("o-variable")).unit;
  document.getElementById("o-min-label").textContent = "From" + unit(v);
  document.getElementById("o-max-label").textContent = "To" + unit(v);
  const c = valueOf("o-constraint");
  const cu = c ? metricInfo(c).unit : "";
  document.getElementById("o-cmin-label").textContent = "at least" + unit(cu);
  document.getElementById("o-cmax-label").textContent = "at most" + unit(cu);
}

function clearFormErrors(form) {
  for (const e of form.querySelectorAll(".field-error")) e.textContent = "";
  for (const i of form.querySelectorAll("[aria-invalid]")) i.removeAttribute("aria-invalid");
}

/** Shows `message` beside the field of `form` that `field` names (see above). */
function showFormError(form, field, message, jsonKey, edited) {
  let best = null;
  if (field && !edited) {
    for (const input of form.querySelectorAll("[data-field]")) {
      const f = input.dataset.field;
      const matches = field === f || field.startsWith(f + ".") || field.startsWith(f + "[");
      if (matches && (!best || f.length > best.dataset.field.length)) best = input;
    }
  }
  const key = best ? best.dataset.field : jsonKey;
  // Beside a guided field the problem's own field goes without saying, and a spec path the
  // message then starts with is named as the form names it.
  const shown = best ? besideField(field, message) : message;
  form.querySelector('[data-error-for="' + CSS.escape(key) + '"]').textContent =
    (best ? "" : (field ? field + ": " : "")) + shown;
  if (best) {
    best.setAttribute("aria-invalid", "true");
    // A field in a folded part of the form (the robust inputs) is unfolded to be seen.
    const folded = best.closest("details");
    if (folded) folded.open = true;
    best.focus();
  } else {
    document.getElementById(guided[form.id].box).closest("details").open = true;
  }
}

function setupGuided(formId, boxId, jsonKey, build, url, page) {
  const form = document.getElementById(formId);
  const box = document.getElementById(boxId);
  const g = (guided[formId] = { box: boxId, generated: "" });
  const regenerate = () => {
    g.generated = JSON.stringify(build(), null, 1);
    box.value = g.generated;
  };
  for (const input of form.querySelectorAll("input, select")) {
    input.addEventListener("input", () => { showGuidedUnits(); regenerate(); });
    input.addEventListener("change", () => { showGuidedUnits(); regenerate(); });
  }
  regenerate();
  form.addEventListener("submit", async (event) => {
    event.preventDefault();
    clearFormErrors(form);
    const edited = box.value !== g.generated;
    let body;
    try {
      body = JSON.parse(box.value);
    } catch (e) {
      showFormError(form, "", "not JSON: " + e.message, jsonKey, true);
      return;
    }
    try {
      const res = await request(url, {
        method: "POST",
        headers: { "content-type": "application/json" },
        body: JSON.stringify(body),
      });
      const made = await res.json();
      window.location.assign(page + encodeURIComponent(made.id));
    } catch (e) {
      const p = e instanceof ApiProblem ? e.problem : {};
      showFormError(form, p.field || "", e instanceof ApiProblem ? e.message : "could not reach the service: " + e.message, jsonKey, edited);
    }
  });
}

function setupGuidedForms() {
  const fields = numericFields();
  fillSelect(document.getElementById("s-axis"), fields, "track.tuning_hz");
  fillSelect(document.getElementById("o-variable"), fields, "track.tuning_hz");
  const metrics = guidedMetrics();
  fillSelect(document.getElementById("o-objective"), metrics, "peak_corrugation_growth_per_pass");
  fillSelect(document.getElementById("o-constraint"), [["", "none"], ...metrics], "");
  showGuidedUnits();
  setupGuided("study-form", "f-study", "study", buildStudy, "/v1/studies", "/ui/studies/");
  setupGuided("optimisation-form", "f-optimisation", "optimisation", buildOptimisation, "/v1/optimisations", "/ui/optimisations/");
  document.body.dataset.formsReady = "1";
}

const study = { id: "", results: null, charted: false, study: null, runsAt: 0 };

// One results cell by its column's kind (docs/studies.md): a band is the band most seeds peak
// in with their count; a deterministic value has its exact difference and no interval; a
// seeded one its mean ± sd and the paired difference from the baseline with its 95 %
// interval, `*` where it is called. Passages and days to the limit mark their extrapolated
// seeds (†k/n); the best point of the column and those tied with it are marked too.
// In a robust study a cell's first lines are the nominal design's, and a last line its
// robust value: the statistic over the conditions (mean over the seeds), the spread of the
// conditions' means and the paired difference from the baseline's robust value.
function resultCell(r, row, m, name, kind, robust) {
  const v = (x) => metricValue(name, x);
  const lines = [];
  let delta = "";
  if (kind === "band") {
    lines.push(m.mode ? v(m.mode.value) + " (" + m.mode.seeds + "/" + fmt.plural(m.mode.of, "seed") + ")" : "–");
  } else if (kind === "deterministic") {
    lines.push(m.stat ? v(m.stat.mean) : "–");
    if (m.difference !== null && m.stat) delta = "Δ " + v(m.difference) + " (exact)";
  } else {
    lines.push(m.stat ? v(m.stat.mean) + " ± " + v(m.stat.sd) : "–");
    const p = m.paired;
    if (p) {
      delta = "Δ " + v(p.mean)
        + (p.interval ? " [" + v(p.interval[0]) + ", " + v(p.interval[1]) + "]" : " (no interval)")
        + (p.called ? " *" : "")
        + (p.pairs < row.runs ? " (" + fmt.plural(p.pairs, "pair") + ")" : "");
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
  if (robust && r.robust) children.push(robustLine(r, row, robust, name));
  return el("td", {
    "data-kind": kind,
    "data-called": m.paired ? String(m.paired.called) : "",
    "data-standing": standing,
    "data-extrapolated": m.extrapolated ? String(m.extrapolated) : "",
  }, children);
}

/** The robust line of a results cell (see `resultCell`). */
function robustLine(r, row, c, name) {
  const v = (x) => metricValue(name, x);
  const st = r.robust.statistic;
  const what = typeof st === "string" ? st : "q" + st.quantile;
  let text = "robust (" + what + ", " + fmt.plural(r.robust.conditions.length, "condition") + "): "
    + (c.stat ? v(c.stat.mean) : "–");
  if (c.spread) text += "; conditions " + v(c.spread.min) + "…" + v(c.spread.max);
  const p = c.paired;
  if (p) {
    text += "; Δ " + v(p.mean) + (p.interval ? " [" + v(p.interval[0]) + ", " + v(p.interval[1]) + "]" : " (no interval)")
      + (p.called ? " *" : "");
  } else if (c.difference !== null && c.difference !== undefined) {
    text += "; Δ " + v(c.difference) + " (exact)";
  }
  const best = r.robust.best.find((b) => b.metric === name);
  if (best && best.point === row.point) text += " ★ robust best";
  else if (best && best.tied.includes(row.point)) text += " ≈ robust best";
  return el("span", { class: "delta robust" + (p && p.called ? " called" : ""), text });
}

/**
 * The settings of each row, one per axis: a point's own axis values; a baseline that is one
 * of the points (`baseline.point`, an optimisation's batch) its own values too; a `set`
 * baseline the value it sets on an axis it sets (`track.damper` none), else the value all
 * the points it serves share, or "as the base spec" where they differ; the default baseline
 * (the base spec itself) "as the base spec".
 */
function rowSettings(r, row, spec) {
  if (!row.baseline || row.values.length === r.axes.length) {
    return r.axes.map((axis, i) => fieldValue(axis, row.values[i]));
  }
  const set = (spec && spec.baseline && spec.baseline.set) || {};
  const served = r.rows.filter((p) => p.baseline_point === row.point);
  return r.axes.map((axis, i) => {
    if (Object.prototype.hasOwnProperty.call(set, axis)) return fieldValue(axis, set[axis]);
    const vals = new Set(served.map((p) => fieldValue(axis, p.values[i])));
    return vals.size === 1 && Object.keys(set).length ? [...vals][0] : "as the base spec";
  });
}

/** What each Δ is measured from, in words: the baseline rows with their settings. */
function baselineText(r, spec) {
  const bases = r.rows.filter((row) => row.baseline);
  const set = spec && spec.baseline && spec.baseline.set;
  const parts = bases.map((row) => {
    let what;
    if (row.values.length === r.axes.length) {
      what = "point " + row.point + ", one of the study's own points (" + pointText(r.axes, row.values)
        + "), not a track without a damper";
    } else if (set) {
      what = "point " + row.point + ": " + Object.entries(set).map(([k, v]) => fieldSetting(k, v)).join(", ")
        + (r.axes.some((a) => !(a in set)) ? ", the other settings as the points it serves" : "");
    } else {
      what = "point " + row.point + ": the base spec";
    }
    return what;
  });
  return "Δ is measured from the row's baseline — " + parts.join("; ") + ".";
}

function showResults(r, spec) {
  const head = document.querySelector("#results-table thead");
  const body = document.querySelector("#results-table tbody");
  head.replaceChildren(el("tr", {}, [
    el("th", { text: "Point" }),
    ...r.axes.map((a) => el("th", { "data-axis": a, text: fieldHead(a) })),
    el("th", { text: "Runs" }),
    el("th", { text: "Absorber natural frequency (Hz)" }),
    ...r.columns.map((c) => el("th", { "data-metric": c[0], text: metricHead(c[0]) })),
  ]));
  body.replaceChildren(...r.rows.map((row) => el("tr", {
    "data-point": String(row.point), class: row.baseline ? "baseline" : "",
  }, [
    el("td", { text: row.baseline ? row.point + " (baseline)" : String(row.point) }),
    ...rowSettings(r, row, spec).map((v) => el("td", { text: v })),
    el("td", { text: row.succeeded + "/" + row.runs
      + (row.extrapolated_seeds ? ", " + row.extrapolated_seeds + " extrapolated" : "")
      + (row.problems.length ? " — " + row.problems.join("; ") : "") }),
    el("td", { class: "num", text: isNum(row.track.absorber_natural_frequency_hz) ? fmt.num(row.track.absorber_natural_frequency_hz, 4) : "–" }),
    ...row.metrics.map((m, i) => resultCell(r, row, m, r.columns[i][0], r.columns[i][3], row.robust ? row.robust[i] : null)),
  ])));
  document.getElementById("results-baseline").textContent = baselineText(r, spec);
}

/** The runs of the study (its jobs), found in the job list's pages (newest first, at most
 * five pages of 100), each with its point's settings, its seed and its status. */
async function showRuns(s, r) {
  const wanted = new Set((s.links.jobs || []).map((u) => u.split("/").pop()));
  const found = [];
  let cursor = null;
  for (let page = 0; page < 5 && found.length < wanted.size; page++) {
    const list = await getJson("/v1/jobs?limit=100" + (cursor ? "&cursor=" + encodeURIComponent(cursor) : ""));
    for (const j of list.items) if (wanted.has(j.id)) found.push(j);
    cursor = list.next_cursor;
    if (!cursor) break;
  }
  const axes = r ? r.axes : [];
  const rows = found.map((j) => {
    // The engine names a run "STUDY #POINT seed SEED".
    const m = / #(\d+) seed (\d+)$/.exec(j.name);
    const point = m ? Number(m[1]) : null;
    const row = r && point !== null ? r.rows.find((x) => x.point === point) : null;
    const settings = row ? (row.baseline && row.values.length !== axes.length ? "baseline" : pointText(axes, row.values)) : "";
    return { j, point, seed: m ? m[2] : "", settings };
  }).sort((a, b) => (a.point - b.point) || (Number(a.seed) - Number(b.seed)));
  document.querySelector("#runs-table tbody").replaceChildren(...rows.map(({ j, point, seed, settings }) => el("tr", {
    "data-job-id": j.id, "data-status": j.status,
  }, [
    el("td", {}, [el("a", { href: "/ui/jobs/" + encodeURIComponent(j.id), text: point !== null ? "point " + point + ", seed " + seed : j.name })]),
    el("td", { text: settings }),
    el("td", {}, [statusBadge(j.status)]),
    el("td", { class: "num", text: fmt.int(j.progress.iteration) + " of " + fmt.plural(j.progress.iterations, "iteration") }),
  ])));
  const missing = wanted.size - found.length;
  document.getElementById("runs-note").textContent = missing > 0
    ? fmt.plural(missing, "older job") + " not listed here (see the study's JSON)." : "";
  document.body.dataset.runs = String(found.length);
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
  // The day's noise level at fitting is there when the traffic gives trains per day.
  const metrics = ["peak_growth_per_pass", "final_exceedance_db", "passes_to_limit", "decay_rate_500_2000_db_per_m", "noise_day_at_fitting_dba"]
    .filter((m) => r.columns.some((c) => c[0] === m));
  // A line chart per metric, the paired difference from the baseline for a metric that
  // varies with the seed, and with two or more axes the heat map over the first two.
  const kind = (m) => (r.columns.find((c) => c[0] === m) || [])[3];
  const label = (m) => metricInfo(m).label;
  const charts = metrics.flatMap((m) => [
    [m, m + ".svg", label(m)],
    ...(kind(m) === "seeded" ? [[m, m + ".difference.svg", "Δ " + label(m) + ", from the baseline (paired, 95 %)"]] : []),
    ...(r.axes.length > 1 ? [[m, m + ".heatmap.svg", label(m) + " over " + inSentence(fieldInfo(r.axes[0]).label) + " × " + inSentence(fieldInfo(r.axes[1]).label)]] : []),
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
      study.study = s;
      document.getElementById("study-name").textContent = s.name || s.id;
      const of = document.getElementById("study-optimisation");
      if (s.links.optimisation && of && !study.batchShown) {
        study.batchShown = true;
        const optId = s.links.optimisation.split("/").pop();
        let o = null, known = new Map();
        try {
          o = await getJson("/v1/optimisations/" + encodeURIComponent(optId));
          known = await studiesOf(optId);
        } catch (_) { /* titled by its own name */ }
        const ids = o ? (o.links.studies || []).map((u) => u.split("/").pop()) : [];
        const title = batchTitle(s, o ? o.name : s.name, ids, known);
        document.getElementById("study-name").textContent = title;
        document.title = "railwear — " + title;
        const comparison = isComparison(s);
        const reference = [...known.values()].find(isComparison);
        const children = [comparison ? "The comparison of the optimum with its baseline, for " : "One batch of points of ", el("a", {
          href: "/ui/optimisations/" + encodeURIComponent(optId),
          text: "the optimisation " + (o ? "“" + o.name + "”" : ""),
        }), " (deleted with it)."];
        if (!comparison) {
          children.push(" Its first point is the baseline of its Δ columns; the search has no undamped point in a batch.");
          if (reference) {
            children.push(" The optimum against the spec's baseline: ", el("a", {
              href: "/ui/studies/" + encodeURIComponent(reference.id), text: "the baseline comparison",
            }), ".");
          }
        }
        of.replaceChildren(...children);
        of.hidden = false;
      }
      const badge = document.getElementById("study-status");
      badge.textContent = s.status;
      badge.className = "status " + s.status;
      document.body.dataset.status = s.status;
      const p = s.progress;
      document.getElementById("study-progress").value = p.fraction;
      document.getElementById("study-progress-text").textContent =
        fmt.int(p.iterations_done) + " of " + fmt.plural(p.iterations, "iteration") + ", " + fmt.plural(p.runs, "run") + " in " + fmt.plural(p.jobs, "job");
      document.getElementById("study-cancel").hidden = TERMINAL.has(s.status);
      const r = await getJson(base + "/results");
      showResults(r, s.spec);
      // The runs' statuses: at most every 3 s while it runs, and once at the end.
      if (TERMINAL.has(s.status) || Date.now() - study.runsAt > 3000) {
        study.runsAt = Date.now();
        await showRuns(s, r).catch(() => {});
      }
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

/** A value with `digits` decimals and its unit: "12.500 m". */
function fixedWith(v, digits, unit) {
  return isNum(v) ? fmt.fixed(v, digits) + (unit || "") : "–";
}

function fmtExceedance(db) {
  const text = fmt.db(db);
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
    ["Length", fixedWith(r.length_m, 3, " m")],
    ["Samples", fmt.int(r.samples)],
    ["Step", fixedWith(r.dx_m * 1000, 3, " mm")],
    ["Max. exceedance of the ISO 3095 limit", fmtExceedance(r.max_exceedance_db)],
    ["Stored", fmt.time(r.created_at)],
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
    el("td", { class: "num", text: fixedWith(r.length_m, 2, " m") }),
    el("td", { class: "num", "data-col": "samples", text: fmt.int(r.samples) }),
    el("td", { class: "num", text: fmt.db(r.max_exceedance_db) }),
    el("td", { class: "muted", text: fmt.time(r.created_at) }),
    el("td", { class: "row-actions" }, [chart, " ", remove]),
  ]);
}

/** Fills a record <select>, keeping its choice while that record is still listed. */
function fillRecordSelect(select, records, fallback) {
  const keep = select.value;
  select.replaceChildren(el("option", { value: "", text: "— choose a record —" }),
    ...records.map((r) => el("option", { value: r.id, text: r.name + " · " + fmt.time(r.created_at) })));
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
    ? " (95 %: " + fmt.sci(c.interval_95_kg_per_n_m[0]) + " … " + fmt.sci(c.interval_95_kg_per_n_m[1]) + ")"
    : "";
  const ratio = typeof c.coefficient_kg_per_n_m === "number" && typeof c.reference_coefficient_kg_per_n_m === "number" &&
    c.reference_coefficient_kg_per_n_m !== 0
    ? " — " + fmt.num(c.coefficient_kg_per_n_m / c.reference_coefficient_kg_per_n_m) + " × the reference"
    : "";
  const rows = [
    ["Id", el("code", { class: "id", text: c.id })],
    ["Before", recordLabel(c.before)],
    ["After", recordLabel(c.after)],
    ["Wheel passages between", typeof c.wheel_passages === "number" ? fmt.count(c.wheel_passages) : "–"],
    ["Mode", c.mode || "–"],
    ["Seeds", Array.isArray(c.seeds) ? c.seeds.join(", ") : "–"],
    ["Wear coefficient K", fmt.sci(c.coefficient_kg_per_n_m) + " kg/(N·m)" + interval],
    ["Reference K", fmt.sci(c.reference_coefficient_kg_per_n_m) + " kg/(N·m)" + ratio],
    ["R²", fixedWith(c.r_squared, 3)],
    ["RMS residual", fixedWith(c.rms_residual_db, 2, " dB")],
  ];
  document.getElementById("cal-facts").replaceChildren(...rows.flatMap(([k, v]) => [
    el("dt", { text: k }),
    el("dd", { "data-fact": k }, [v]),
  ]));
  document.getElementById("cal-note").textContent = c.per_train || "";
  const bands = Array.isArray(c.bands) ? c.bands : [];
  document.querySelector("#band-table tbody").replaceChildren(...bands.map((b) => el("tr", {}, [
    el("td", { class: "num", text: String(b.wavelength_m) }),
    el("td", { class: "num", text: fixedWith(b.measured_growth_db, 2) }),
    el("td", { class: "num", text: fixedWith(b.predicted_growth_db, 2) }),
    el("td", { class: "num", text: fixedWith(b.residual_db, 2) }),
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
    el("td", { class: "num", text: fmt.sci(c.coefficient_kg_per_n_m) }),
    el("td", { class: "num", text: fixedWith(c.r_squared, 3) }),
    el("td", { class: "num", text: typeof c.wheel_passages === "number" ? fmt.count(c.wheel_passages) : "–" }),
    el("td", { class: "muted", text: fmt.time(c.created_at) }),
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

/** "Absorber tuning 1,211.6 Hz, Absorber mass 18 kg". */
function pointText(paths, values) {
  return paths.map((p, i) => fieldSetting(p, values[i])).join(", ");
}

function optimisationRow(o) {
  const link = el("a", { href: "/ui/optimisations/" + encodeURIComponent(o.id), text: o.name || o.id });
  return el("tr", { "data-status": o.status }, [
    el("td", {}, [link]),
    el("td", {}, [statusBadge(o.status)]),
    el("td", { class: "num", text: fmt.int(o.progress.evaluations) + " of " + fmt.int(o.progress.budget) }),
    el("td", { class: "num", text: o.best ? metricWithUnit(o.objective, o.best.objective, 4) : "–" }),
    el("td", { class: "muted wide-only", text: fmt.time(o.created_at) }),
  ]);
}

async function refreshOptimisations() {
  const body = document.querySelector("#optimisation-table tbody");
  if (!body) return;
  try {
    const page = await getJson("/v1/optimisations?limit=50");
    parents.optimisations = new Map(page.items.map((o) => [o.id, { name: o.name || o.id }]));
    body.replaceChildren(...page.items.map(optimisationRow));
    showStudies();
    document.getElementById("optimisations-empty").hidden = page.items.length > 0;
    document.getElementById("optimisation-table").hidden = page.items.length === 0;
  } catch (_) {
    // The job list shows the service's problem.
  }
}

const optimisation = { id: "", shown: -1, charts: null, constraints: [], compared: false, studyCount: 0, studies: null };

/** A constraint as read: "Absorber mass ≤ 20 kg", "Peak growth rate ≤ 1.2 10⁻⁶ per wheel passage". */
function constraintText(c) {
  const bound = (v) => (c.metric ? metricWithUnit(c.metric, v) : fieldValue(c.field, v));
  const label = c.metric ? metricInfo(c.metric).label : fieldInfo(c.field).label;
  const parts = [];
  if (isNum(c.min)) parts.push("≥ " + bound(c.min));
  if (isNum(c.max)) parts.push("≤ " + bound(c.max));
  return label + " " + parts.join(" and ");
}

/** A constraint's value at an evaluation, in the unit its column head names. */
function constraintValue(c, v) {
  if (!isNum(v)) return "–";
  return c.metric ? metricValue(c.metric, v) : fmt.num(v, 5);
}

function showEvaluations(o) {
  const table = document.getElementById("evaluations-table");
  const cons = optimisation.constraints;
  const head = el("tr", {}, [
    el("th", { text: "#" }),
    el("th", { text: "Generation" }),
    ...o.variables.map((v) => el("th", { text: fieldHead(v) })),
    el("th", { text: metricHead(o.objective) }),
    ...cons.map((c) => el("th", { text: "Constraint: " + (c.metric ? metricHead(c.metric) : fieldHead(c.field)) })),
    el("th", { text: "Feasible" }),
    el("th", { text: "Note" }),
  ]);
  table.tHead.replaceChildren(head);
  const best = o.best ? o.best.index : -1;
  const rows = (o.evaluations || []).map((e) => el("tr", {
    "data-index": String(e.index), class: e.index === best ? "best" : "",
  }, [
    el("td", { text: fmt.int(e.index + 1) + (e.index === best ? " ★" : "") }),
    el("td", { text: fmt.int(e.generation) }),
    ...e.variables.map((x) => el("td", { class: "num", text: fmt.num(x, 5) })),
    el("td", { class: "num", text: metricValue(o.objective, e.objective, 4) }),
    ...cons.map((c, i) => el("td", { class: "num", "data-constraint": String(i), text: constraintValue(c, (e.constraints || [])[i]) })),
    el("td", { text: e.feasible ? "yes" : "no" }),
    el("td", { text: e.problem || "" }),
  ]));
  table.tBodies[0].replaceChildren(...rows);
}

/** The search's settings: each variable with its bounds and scale, the objective, the
 * constraints, the seeds and the baseline. */
function showSettings(o) {
  const spec = o.spec || {};
  const vars = Array.isArray(spec.variables) ? spec.variables : [];
  const rows = [];
  for (const v of vars) {
    rows.push([fieldInfo(v.path).label, "from " + fieldValue(v.path, v.min) + " to " + fieldValue(v.path, v.max)
      + (v.scale === "log" ? ", log scale" : "") + (v.integer ? ", whole numbers" : "")]);
  }
  rows.push(["Objective", (o.direction === "maximise" ? "maximise " : "minimise ") + inSentence(metricInfo(o.objective).label)
    + " (mean over the seeds)"]);
  optimisation.constraints = Array.isArray(spec.constraints) ? spec.constraints : [];
  rows.push(["Constraints", optimisation.constraints.length ? optimisation.constraints.map(constraintText).join("; ") : "none"]);
  rows.push(["Seeds", o.seeds.join(", ")]);
  rows.push(["Baseline", spec.baseline && spec.baseline.set
    ? Object.entries(spec.baseline.set).map(([k, v]) => fieldSetting(k, v)).join(", ")
    : "none given"]);
  document.getElementById("opt-settings").replaceChildren(...rows.flatMap(([k, v]) => [
    el("dt", { text: k }), el("dd", { "data-setting": k, text: v }),
  ]));
}

/** The studies of the search, linked: its batches and its comparison with the baseline. */
async function showBatches(o) {
  const ids = (o.links.studies || []).map((u) => u.split("/").pop());
  const box = document.getElementById("opt-batches");
  if (!ids.length) {
    box.replaceChildren("No batch has started yet.");
    return;
  }
  if (ids.length !== optimisation.studyCount) {
    optimisation.studyCount = ids.length;
    try { optimisation.studies = await studiesOf(optimisation.id); } catch (_) { /* labelled as batches */ }
  }
  const known = optimisation.studies || new Map();
  let k = 0;
  const links = ids.flatMap((id, i) => {
    const comparison = known.has(id) && isComparison(known.get(id));
    const text = comparison ? "baseline comparison" : "batch " + (++k);
    return [i ? ", " : "", el("a", { href: "/ui/studies/" + encodeURIComponent(id), "data-kind": comparison ? "comparison" : "batch", text })];
  });
  box.replaceChildren("Studies of this search (each with its runs): ", ...links);
}

/** What the optimum is worth against the spec's baseline and the equal-budget grid (the
 * result's `comparison`, paired seed by seed). */
function showComparison(o, r) {
  const box = document.getElementById("opt-comparison");
  const c = r && r.comparison;
  const unit = metricInfo(o.objective).unit;
  const label = metricInfo(o.objective).label;
  const paired = (p) => valueWithUnit(metricValue(o.objective, p.mean) + (p.interval
    ? " [" + metricValue(o.objective, p.interval[0]) + ", " + metricValue(o.objective, p.interval[1]) + "]" : " (no interval)"), unit)
    + (p.called ? ", called: the 95 % interval excludes 0" : ", not called: the 95 % interval includes 0")
    + ", over " + fmt.plural(p.pairs, "seed");
  const lines = [];
  if (c && c.baseline) {
    const b = c.baseline;
    const set = Object.entries(b.set || {}).map(([k, v]) => fieldSetting(k, v)).join(", ");
    lines.push("Baseline (" + set + "): " + label + " " + metricWithUnit(o.objective, b.objective, 4)
      + (b.optimum_minus_baseline ? "; optimum − baseline Δ " + paired(b.optimum_minus_baseline) : "")
      + (b.problem ? " (" + b.problem + ")" : "") + ".");
  }
  if (c && c.grid) {
    const g = c.grid;
    lines.push("Equal-budget grid (" + fmt.plural(g.points_per_variable, "point") + " per variable)"
      + (g.optimum_minus_best ? ": optimum − grid best Δ " + paired(g.optimum_minus_best) : ": nothing to pair") + ".");
  }
  if (!lines.length) {
    lines.push(TERMINAL.has(o.status)
      ? "No comparison: the spec gives no baseline and no reference grid."
      : o.spec && o.spec.baseline ? "The optimum is compared with the baseline once the search ends."
        : "No baseline is given: the optimum is not compared with one.");
  }
  box.replaceChildren(...lines.map((t) => el("p", { text: t })));
  box.dataset.comparison = c && c.baseline ? "baseline" : c && c.grid ? "grid" : "none";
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
      ...o.variables.map((v, i) => ["variable-" + i + ".svg", metricInfo(o.objective).label + " against " + inSentence(fieldInfo(v).label)])];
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
        fmt.int(p.evaluations) + " of at most " + fmt.plural(p.budget, "evaluation") + ", " + fmt.plural(o.seeds.length, "seed") + " each, "
        + fmt.plural(p.batches, "study", undefined).replace(/studys$/, "studies") + " (" + o.algorithm + ")";
      document.getElementById("opt-batch-text").textContent = p.batch
        ? "Batch running: " + fmt.int(p.batch.iterations_done) + " of " + fmt.plural(p.batch.iterations, "iteration") + " stored" : "";
      const finished = TERMINAL.has(o.status);
      const bestHead = !finished ? "Best feasible point so far"
        : o.status === "succeeded" ? "Best feasible point found" : "Best feasible point before the search " + o.status;
      const m = metricInfo(o.objective);
      document.getElementById("opt-best").textContent = o.best
        ? bestHead + " (evaluation " + fmt.int(o.best.index + 1) + " of " + fmt.int(p.evaluations) + "): " + pointText(o.variables, o.best.variables) +
          " → " + m.label + " " + metricWithUnit(o.objective, o.best.objective, 4)
        : finished ? "No feasible point was found." : "No feasible point yet.";
      if (!optimisation.settings) {
        optimisation.settings = true;
        showSettings(o);
      }
      await showBatches(o);
      document.getElementById("opt-cancel").hidden = TERMINAL.has(o.status);
      if (o.error) {
        const err = document.getElementById("opt-error");
        err.textContent = o.error;
        err.hidden = false;
      }
      const n = p.evaluations;
      if (n !== optimisation.shown || (finished && document.body.dataset.finished !== o.status)) {
        optimisation.shown = n;
        showEvaluations(o);
        document.body.dataset.evaluations = String(n);
        await showOptimisationCharts(o);
      }
      if (finished && !optimisation.compared) {
        optimisation.compared = true;
        let r = null;
        try { r = await getJson(base + "/result"); } catch (_) { r = null; }
        showComparison(o, r);
      } else if (!finished) {
        showComparison(o, null);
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

/**
 * The robust inputs, written once in index.html as `<template id="robust-fieldset">` with ids
 * `P-…`: each `<div data-robust-fieldset="x" data-robust-what="…">` becomes a copy whose ids and
 * label targets carry the prefix `x` ("s" the study form, "o" the optimisation form) and whose
 * summary names the form's kind.
 */
function robustFieldsets() {
  const template = document.getElementById("robust-fieldset");
  if (!template) return;
  for (const slot of document.querySelectorAll("[data-robust-fieldset]")) {
    const prefix = slot.dataset.robustFieldset;
    const copy = template.content.cloneNode(true);
    for (const node of copy.querySelectorAll("[id], label[for]")) {
      if (node.id && node.id.startsWith("P-")) node.id = prefix + node.id.slice(1);
      const target = node.getAttribute("for");
      if (target && target.startsWith("P-")) node.setAttribute("for", prefix + target.slice(1));
    }
    for (const what of copy.querySelectorAll("[data-robust-what]")) {
      what.replaceWith(document.createTextNode(slot.dataset.robustWhat || ""));
    }
    slot.replaceWith(copy);
  }
}

document.addEventListener("DOMContentLoaded", async () => {
  robustFieldsets();
  await loadNames();
  if (document.body.dataset.page === "jobs") {
    jobsPage();
    setupGuidedForms();
    refreshStudies();
    setInterval(refreshStudies, 2000);
    refreshOptimisations();
    setInterval(refreshOptimisations, 2000);
  } else if (document.body.dataset.page === "job") jobPage();
  else if (document.body.dataset.page === "optimisation") optimisationPage();
  else if (document.body.dataset.page === "study") studyPage();
  else if (document.body.dataset.page === "roughness") roughnessPage();
});
