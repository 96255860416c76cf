//! The dashboard: its pages, the job receptance and chart endpoints over HTTP, and the whole
//! page flow in a real headless Chromium driven over WebDriver by chromedriver (submit from the
//! form with a field error first, watch the job page until the job finishes, check every chart
//! rendered, no console errors, exceptions or failed requests in the browser log).
//!
//! The browser tests need Debian's `chromium` and `chromium-driver` (`.ci/run` installs both).
//! They look for `$RAILWEAR_CHROMIUM`, then `/usr/bin/chromium`, then `chromium` on `PATH`, and
//! likewise for `$RAILWEAR_CHROMEDRIVER`, `/usr/bin/chromedriver`, `chromedriver` on `PATH`;
//! without either they are skipped with a message, unless `RAILWEAR_REQUIRE_BROWSER=1` (set by
//! `.ci/run`), where a missing one fails the test.

use std::cell::RefCell;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::str::FromStr;
use std::sync::mpsc;
use std::time::{Duration, Instant};

use fantoccini::error::CmdError;
use fantoccini::wd::WebDriverCompatibleCommand;
use fantoccini::{Client, ClientBuilder, Locator};
use hyper_util::client::legacy::connect::HttpConnector;
use railwear::chart::curve_lines;
use railwear::service::config::ApiToken;
use reqwest::{Method, Url};
use serde_json::{Value, json};

use crate::helpers::{BlockingApp as App, WAIT, small_job};

fn named_job(name: &str, iterations: u32) -> Value {
    let mut job = small_job(iterations);
    job["name"] = json!(name);
    job
}

#[test]
fn pages_and_assets_are_served_with_their_types() {
    let app = App::start();
    let (s, ct, body) = app.get("/");
    assert_eq!(s, 200);
    assert!(ct.starts_with("text/html"), "{ct}");
    assert!(body.contains("/ui/app.js") && body.contains("job-form"));
    let (s, ct, _) = app.get("/ui/app.js");
    assert_eq!((s, ct.starts_with("text/javascript")), (200, true), "{ct}");
    let (s, ct, _) = app.get("/ui/style.css");
    assert_eq!((s, ct.starts_with("text/css")), (200, true), "{ct}");
    // The form defaults are the engine's default spec.
    let (s, _, body) = app.get("/ui/defaults.json");
    assert_eq!(s, 200);
    let d: Value = serde_json::from_str(&body).expect("json");
    assert_eq!(d["iterations"], 10);
    assert_eq!(d["traffic"][0]["share"], 0.44);
    // A job page for any well-formed id (a UUID) is the shell (the script reports a missing
    // job); anything else names no job: a 404 problem.
    let (s, ct, _) = app.get("/ui/jobs/00000000-0000-4000-8000-000000000000");
    assert_eq!((s, ct.starts_with("text/html")), (200, true));
    for bad in ["not%20an%20id", "0000-abcd"] {
        let (s, ct, _) = app.get(&format!("/ui/jobs/{bad}"));
        assert_eq!((s, ct.as_str()), (404, "application/problem+json"), "{bad}");
    }
}

#[test]
fn job_receptance_and_charts_follow_the_job() {
    let app = App::start();
    // A non-canonical track: stiff pads, 0.65 m bays. The receptance is that track's.
    let mut spec = named_job("charts", 2);
    spec["track"] = json!({ "pads": "stiff", "sleeper_spacing_m": 0.65 });
    let id = app.submit(&spec);
    let (s, _, body) = app.get(&format!("/v1/jobs/{id}/receptance?points=50"));
    assert_eq!(s, 200, "{body}");
    let r: Value = serde_json::from_str(&body).expect("json");
    assert_eq!(r["frequency_hz"].as_array().map(Vec::len), Some(50));
    let x_above = r["above_sleeper"]["x_m"].as_f64().expect("x");
    let x_mid = r["mid_span"]["x_m"].as_f64().expect("x");
    // 50 bays of 0.65 m: the middle sleeper is at 25 × 0.65 m, mid-span 0.325 m further.
    assert!((x_above - 16.25).abs() < 1e-9, "{x_above}");
    assert!((x_mid - 16.575).abs() < 0.65 / 8.0, "{x_mid}");
    // Stiff pads stiffen the track: its static-end receptance is below the canonical soft one.
    let (_, _, canon) = app.get("/v1/receptance?points=50");
    let canon: Value = serde_json::from_str(&canon).expect("json");
    let low = |v: &Value| {
        v["above_sleeper"]["magnitude_m_per_n"][0]
            .as_f64()
            .expect("m")
    };
    assert!(low(&r) < low(&canon), "{} vs {}", low(&r), low(&canon));
    // Out-of-range frequencies are refused by name.
    let (s, ct, body) = app.get(&format!("/v1/jobs/{id}/receptance?to=1e9"));
    assert_eq!(
        (s, ct.as_str()),
        (422, "application/problem+json"),
        "{body}"
    );
    assert!(body.contains("\"field\":\"to\""), "{body}");

    app.wait_finished(&id);
    for (chart, min_curves) in [
        ("roughness", 2 + 2),
        ("growth", 2),
        ("force", 2),
        ("receptance", 2),
        ("decay", 2),
        // The one train at iteration 0 and at the last iteration.
        ("noise", 2),
    ] {
        let (s, ct, svg) = app.get(&format!("/v1/jobs/{id}/charts/{chart}.svg"));
        assert_eq!((s, ct.as_str()), (200, "image/svg+xml"), "{chart}");
        assert!(svg.starts_with("<svg"), "{chart}");
        // Each curve is one 2 px polyline, and its legend sample another (axes are 1 px).
        let lines = curve_lines(&svg);
        assert_eq!(lines, 2 * min_curves, "{chart}: {lines} polylines");
    }
    let (_, _, svg) = app.get(&format!("/v1/jobs/{id}/charts/roughness.svg"));
    assert!(svg.contains("iteration 2 (20,000 passages)"), "{svg}");
    assert!(svg.contains("ISO 3095 limit"));
    let (_, _, svg) = app.get(&format!("/v1/jobs/{id}/charts/noise.svg"));
    assert!(svg.contains("regional, iteration 2"), "{svg}");
    assert!(svg.contains("pass-by at 7.5 m: regional"), "{svg}");
    let (s, _, body) = app.get(&format!("/v1/jobs/{id}/charts/nope.svg"));
    assert_eq!(s, 404, "{body}");
    assert!(body.contains("roughness.svg"), "lists the charts: {body}");
    let (s, _, _) = app.get("/v1/jobs/no-such-job/charts/roughness.svg");
    assert_eq!(s, 404);
}

/// The first of `$var`, `/usr/bin/NAME` (Debian's) and `NAME` on `PATH` that is there.
fn find_program(var: &str, name: &str) -> Option<PathBuf> {
    if let Some(p) = std::env::var_os(var) {
        return Some(PathBuf::from(p));
    }
    let debian = Path::new("/usr/bin").join(name);
    if debian.exists() {
        return Some(debian);
    }
    std::env::var_os("PATH").and_then(|paths| {
        std::env::split_paths(&paths)
            .map(|d| d.join(name))
            .find(|p| p.exists())
    })
}

fn chromium() -> Option<PathBuf> {
    find_program("RAILWEAR_CHROMIUM", "chromium")
}

fn chromedriver() -> Option<PathBuf> {
    find_program("RAILWEAR_CHROMEDRIVER", "chromedriver")
}

/// What `url::Url::parse` fails with (fantoccini's commands name it; reqwest re-exports only
/// the `Url` itself).
type UrlError = <Url as FromStr>::Err;

/// One of chromedriver's own commands, outside the WebDriver standard: a POST of `body` to
/// `/session/{id}/{path}`.
#[derive(Debug)]
struct ChromedriverCommand {
    path: &'static str,
    body: Value,
}

impl WebDriverCompatibleCommand for ChromedriverCommand {
    fn endpoint(&self, base_url: &Url, session_id: Option<&str>) -> Result<Url, UrlError> {
        let session = session_id.unwrap_or_default();
        base_url.join(&format!("session/{session}/{}", self.path))
    }

    fn method_and_body(&self, _request_url: &Url) -> (Method, Option<String>) {
        (Method::POST, Some(self.body.to_string()))
    }
}

/// A chromedriver process on an ephemeral loopback port (127.0.0.1 and ::1; it refuses other
/// hosts), killed on drop.
struct Chromedriver {
    child: Child,
    port: u16,
}

impl Chromedriver {
    fn start(path: &Path) -> Self {
        let mut child = Command::new(path)
            .arg("--port=0")
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap_or_else(|e| panic!("{} does not start: {e}", path.display()));
        let stdout = child.stdout.take().expect("chromedriver's stdout");
        let mut driver = Chromedriver { child, port: 0 };
        // "ChromeDriver was started successfully on port N." names the port it chose; the rest
        // of its output is read (and dropped) so that it never blocks on a full pipe.
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || {
            let mut tx = Some(tx);
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                let port = line
                    .strip_prefix("ChromeDriver was started successfully on port ")
                    .and_then(|rest| rest.trim_end_matches('.').parse::<u16>().ok());
                if let Some(port) = port
                    && let Some(tx) = tx.take()
                {
                    let _ = tx.send(port);
                }
            }
        });
        driver.port = rx
            .recv_timeout(WAIT)
            .unwrap_or_else(|e| panic!("chromedriver said no port it listens on: {e}"));
        driver
    }

    fn stop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for Chromedriver {
    fn drop(&mut self) {
        self.stop();
    }
}

/// A headless Chromium window driven through chromedriver that records every console error,
/// exception and failed request (the browser log's SEVERE entries), or None when there is no
/// chromium or chromedriver and they are not required. Its methods block on the WebDriver
/// client, like the tests.
struct Page {
    client: Option<Client>,
    rt: tokio::runtime::Runtime,
    problems: RefCell<Vec<String>>,
    /// Chromium's process (chromedriver's `goog:processID`), waited for on drop.
    browser_pid: Option<u64>,
    driver: Chromedriver,
    /// Removed last, once Chromium is gone.
    _profile: tempfile::TempDir,
}

impl Page {
    fn open() -> Option<Self> {
        let required = std::env::var("RAILWEAR_REQUIRE_BROWSER").is_ok_and(|v| v == "1");
        let Some(browser) = chromium() else {
            assert!(
                !required,
                "RAILWEAR_REQUIRE_BROWSER=1 but no chromium found (apt-get install chromium, or set RAILWEAR_CHROMIUM)"
            );
            eprintln!("SKIPPED: no chromium (install Debian's chromium or set RAILWEAR_CHROMIUM)");
            return None;
        };
        let Some(driver) = chromedriver() else {
            assert!(
                !required,
                "RAILWEAR_REQUIRE_BROWSER=1 but no chromedriver found (apt-get install chromium-driver, or set RAILWEAR_CHROMEDRIVER)"
            );
            eprintln!(
                "SKIPPED: no chromedriver (install Debian's chromium-driver or set RAILWEAR_CHROMEDRIVER)"
            );
            return None;
        };
        let profile = tempfile::tempdir().expect("profile dir");
        let mut args: Vec<String> = [
            "--headless=new",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--window-size=1300,1500",
        ]
        .map(String::from)
        .to_vec();
        args.push(format!("--user-data-dir={}", profile.path().display()));
        let wait_ms = u64::try_from(WAIT.as_millis()).expect("WAIT in ms");
        let Value::Object(capabilities) = json!({
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": browser.to_str().expect("a UTF-8 chromium path"),
                "args": args,
            },
            // The console, uncaught exceptions and failed requests, read back by `collect_problems`.
            "goog:loggingPrefs": { "browser": "ALL" },
            "timeouts": { "pageLoad": wait_ms, "script": wait_ms },
        }) else {
            unreachable!("an object")
        };
        let driver = Chromedriver::start(&driver);
        let rt = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .expect("runtime");
        let client = rt
            .block_on(
                ClientBuilder::new(HttpConnector::new())
                    .capabilities(capabilities)
                    .connect(&format!("http://127.0.0.1:{}", driver.port)),
            )
            .expect("chromedriver starts chromium");
        let browser_pid = client
            .capabilities()
            .and_then(|c| c.get("goog:processID"))
            .and_then(Value::as_u64);
        Some(Page {
            client: Some(client),
            rt,
            problems: RefCell::new(Vec::new()),
            browser_pid,
            driver,
            _profile: profile,
        })
    }

    fn client(&self) -> &Client {
        self.client.as_ref().expect("an open session")
    }

    /// Loads `url` and waits for its load event.
    fn goto(&self, url: &str) {
        self.rt
            .block_on(self.client().goto(url))
            .unwrap_or_else(|e| panic!("loading {url}: {e}"));
    }

    /// The page's URL.
    fn url(&self) -> String {
        self.rt
            .block_on(self.client().current_url())
            .expect("the page's URL")
            .into()
    }

    /// Evaluates `js` in the page as `eval` does (an expression, or statements ending in
    /// one) and gives its value.
    fn eval(&self, js: &str) -> Result<Value, CmdError> {
        self.rt.block_on(
            self.client()
                .execute("return eval(arguments[0]);", vec![json!(js)]),
        )
    }

    /// Evaluates `js` (an expression giving a string) in the page.
    fn eval_string(&self, js: &str) -> String {
        match self.eval(js).expect("evaluate") {
            Value::String(s) => s,
            other => panic!("{js} gave {other:?}"),
        }
    }

    /// Waits until the expression `js` is true in the page. An evaluation that fails because
    /// the page is navigating (a click that loads the next page, say) counts as "not yet".
    fn wait_true(&self, js: &str, what: &str) {
        let start = Instant::now();
        loop {
            match self.eval(js) {
                Ok(Value::Bool(true)) => return,
                Ok(_) => {}
                Err(e) => assert!(
                    start.elapsed() < WAIT,
                    "timed out waiting for {what}: last evaluation failed: {e}"
                ),
            }
            assert!(start.elapsed() < WAIT, "timed out waiting for {what}");
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Chooses the file at the absolute `path` in the file input `selector`.
    fn upload(&self, selector: &str, path: &str) {
        self.rt
            .block_on(async {
                self.client()
                    .find(Locator::Css(selector))
                    .await?
                    .send_keys(path)
                    .await
            })
            .unwrap_or_else(|e| panic!("choosing {path} in {selector}: {e}"));
    }

    /// A PNG of the viewport.
    fn screenshot(&self) -> Result<Vec<u8>, CmdError> {
        self.rt.block_on(self.client().screenshot())
    }

    /// Emulates a screen of `width` × `height` CSS pixels at scale 1 (Chromium's device
    /// metrics, through chromedriver's CDP passthrough), so that the page is exactly that wide.
    fn set_viewport(&self, width: u32, height: u32) -> Result<Value, CmdError> {
        self.rt
            .block_on(self.client().issue_cmd(ChromedriverCommand {
                path: "goog/cdp/execute",
                body: json!({
                    "cmd": "Emulation.setDeviceMetricsOverride",
                    "params": {
                        "width": width,
                        "height": height,
                        "deviceScaleFactor": 1.0,
                        "mobile": false,
                    },
                }),
            }))
    }

    /// Moves the browser log's new SEVERE entries (console.error and console.assert, uncaught
    /// exceptions, failed requests: "URL - Failed to load resource: ...") into the problems.
    /// chromedriver gives each entry once, on the first read after it.
    fn collect_problems(&self) {
        let entries = self
            .rt
            .block_on(self.client().issue_cmd(ChromedriverCommand {
                path: "se/log",
                body: json!({ "type": "browser" }),
            }))
            .expect("the browser log");
        let mut problems = self.problems.borrow_mut();
        for entry in entries.as_array().into_iter().flatten() {
            if entry["level"] == "SEVERE" {
                problems.push(entry["message"].as_str().unwrap_or_default().to_string());
            }
        }
    }

    /// Removes the recorded problems matching `expected`; returns how many there were.
    fn take_expected(&self, expected: impl Fn(&str) -> bool) -> usize {
        self.collect_problems();
        let mut p = self.problems.borrow_mut();
        let n = p.len();
        p.retain(|t| !expected(t));
        n - p.len()
    }

    fn assert_no_problems(&self) {
        // A chart or the limit line refused for load (503, the on-demand pool full while the
        // page asks for its charts at once), or a study's results asked for before its track
        // facts are computed (503 with Retry-After, stop 42), is retried by the page after its
        // Retry-After, so the browser's log of the refusal is not a problem: the assertions
        // check that what it asked for rendered.
        self.take_expected(|t| {
            t.contains("status of 503")
                && failed_url(t).is_some_and(|u| {
                    u.contains("/charts/") || u.ends_with("/limit") || u.ends_with("/results")
                })
        });
        let problems = self.problems.borrow().clone();
        assert!(problems.is_empty(), "browser errors: {problems:#?}");
    }
}

impl Drop for Page {
    fn drop(&mut self) {
        // Ending the session closes Chromium; chromedriver goes next. Should Chromium still
        // run (a session that would not close), it is killed, so that neither it nor its
        // profile outlives the test.
        if let Some(client) = self.client.take() {
            let close =
                async { tokio::time::timeout(Duration::from_secs(20), client.close()).await };
            let _ = self.rt.block_on(close);
        }
        self.driver.stop();
        if let Some(pid) = self.browser_pid {
            let alive = || Path::new(&format!("/proc/{pid}")).exists();
            let start = Instant::now();
            while alive() && start.elapsed() < Duration::from_secs(10) {
                std::thread::sleep(Duration::from_millis(50));
            }
            if alive() {
                let _ = Command::new("kill")
                    .args(["-KILL", &pid.to_string()])
                    .status();
            }
        }
    }
}

/// The URL of a failed request's log entry ("URL - Failed to load resource: ...").
fn failed_url(t: &str) -> Option<&str> {
    t.split_once(" - Failed to load resource")
        .map(|(url, _)| url)
}

/// The browser's log of a `/v1/jobs/{id}/limit` answered 404.
fn limit_404(t: &str) -> bool {
    t.contains("404") && t.contains("/limit")
}

/// Checks that the job page (open on the finished job `id`) shows the job's ISO 3095 limit
/// crossing as the service gives it: the passages, the days when known, "extrapolated" when
/// it is; hidden while unknown. A service without the route (404) hides it too; returns
/// whether the route exists.
fn assert_limit_shown(page: &Page, app: &App, id: &str, headers: &[(&str, &str)]) -> bool {
    let (s, _, body) = app.get_with(&format!("/v1/jobs/{id}/limit"), headers);
    assert!(matches!(s, 200 | 404), "{s} {body}");
    let limit: Value = if s == 200 {
        serde_json::from_str(&body).expect("json")
    } else {
        Value::Null
    };
    if !limit["passes_to_limit"].is_number() {
        page.wait_true(
            "document.body.dataset.limit === 'unknown' && document.getElementById('job-limit').hidden",
            "the limit line hidden while the crossing is unknown",
        );
        return s == 200;
    }
    let extrapolated = limit["extrapolated"] == json!(true);
    page.wait_true(
        &format!(
            "document.body.dataset.limit === {} && !document.getElementById('job-limit').hidden",
            json!(if extrapolated {
                "extrapolated"
            } else {
                "reached"
            })
        ),
        "the limit line",
    );
    let text = page.eval_string("document.getElementById('job-limit').textContent");
    assert!(text.starts_with("ISO 3095 limit after "), "{text}");
    assert!(text.contains(" wheel passages"), "{text}");
    assert_eq!(
        text.contains("extrapolated"),
        extrapolated,
        "{text} for {limit}"
    );
    assert_eq!(
        text.contains(" days"),
        limit["days_to_limit"].is_number(),
        "{text} for {limit}"
    );
    true
}

/// What a reader of the open page must not see, as the page's script finds it in the visible
/// text (outside code, form controls and options): exponent notation (`4.0e+4`, `1.404e5`),
/// `-0`, a singular count with a plural noun ("1 iterations"), `undefined`/`NaN`, raw spec
/// paths and metric ids (`track.tuning_hz`, `peak_corrugation_growth_per_pass`), and chart
/// ticks written with a useless `.0` (`10.0`, `-160.0`). Gives the offending texts.
const READER_CHECK: &str = r#"(() => {
  const bad = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  while (walker.nextNode()) {
    const n = walker.currentNode;
    const host = n.parentElement;
    if (!host || host.closest('code, input, textarea, select, option, script, style')) continue;
    if (!host.checkVisibility()) continue;
    // Ids (UUIDs) may hold anything that looks like a number.
    const t = n.textContent.replace(/[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}/gi, 'ID');
    const rules = [
      [/(^|[\s(=:\[])[-+]?\d+(\.\d+)?e[+-]?\d+\b/i, 'exponent'],
      [/(^|[^\w.])-0(\.0+)?(?![\d.])/, 'minus zero'],
      [/(^|[^\d.,])1 (iterations|seeds|runs|jobs|evaluations|pairs|batches|points|passages)\b/, 'plural of 1'],
      [/\b(undefined|NaN)\b/, 'no value'],
      [/\b[a-z][a-z0-9]*(_[a-z0-9]+)+\b/, 'snake_case id'],
      [/\b(track|traffic|modal|initial_roughness)\.[a-z]/, 'spec path'],
    ];
    for (const [re, what] of rules) if (re.test(t)) bad.push(what + ': ' + JSON.stringify(t.trim().slice(0, 120)));
    if (host.closest('svg') && /^-?\d[\d,]*\.0+$/.test(t.trim())) bad.push('tick: ' + t.trim());
  }
  return JSON.stringify(bad);
})()"#;

/// The elements wider than the window (what makes the page scroll sideways), for a failure's
/// message.
const TOO_WIDE: &str = r#"JSON.stringify({
  scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth,
  wide: [...document.querySelectorAll('body *')]
    .filter((e) => e.getBoundingClientRect().right > window.innerWidth + 0.5 && e.checkVisibility())
    .slice(0, 8).map((e) => e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') + (e.className && typeof e.className === 'string' ? '.' + e.className.split(' ')[0] : '')
      + ' ' + Math.round(e.getBoundingClientRect().right))
})"#;

/// The elements that stick out of their card on the right (a wide table must scroll inside
/// its `.table-wrap` instead; what is inside a scroll box or a chart is not counted).
const OUT_OF_CARD: &str = r#"JSON.stringify([...document.querySelectorAll('.card')].flatMap((card) => {
  const edge = card.getBoundingClientRect().right + 0.5;
  return [...card.querySelectorAll('*')]
    .filter((e) => !e.parentElement.closest('.table-wrap, svg') && e.checkVisibility())
    .filter((e) => e.getBoundingClientRect().right > edge)
    .map((e) => e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') + ' ' + Math.round(e.getBoundingClientRect().right)
      + ' > ' + Math.round(edge));
}).slice(0, 8))"#;

/// Checks the open page (`name` in the messages and screenshots) as a reader sees it at a
/// laptop's 1400 px and a phone's 390 px: no page-wide horizontal scroll and nothing out of its
/// card ([`OUT_OF_CARD`]: a wide table scrolls inside its card), and none of [`READER_CHECK`]'s machine forms in its text. Saves a
/// screenshot at each width (`dashboard-NAME-WIDTH.png` in the test's temp dir) and leaves the
/// page at 1400 px. Gives the page's visible text.
fn check_reading(page: &Page, name: &str) -> String {
    // Tall windows, so that the screenshots show most of the page.
    for (width, height) in [(390, 2400), (1400, 2600)] {
        page.set_viewport(width, height).expect("the viewport");
        page.wait_true(
            &format!("window.innerWidth === {width}"),
            "the emulated width",
        );
        // Layout after a resize is synchronous on the read of scrollWidth; nothing to wait for.
        let fits = page
            .eval("document.documentElement.scrollWidth <= window.innerWidth")
            .expect("measure");
        assert_eq!(
            fits,
            Value::Bool(true),
            "{name} scrolls sideways at {width} px: {}",
            page.eval_string(TOO_WIDE)
        );
        let out: Vec<String> = serde_json::from_str(&page.eval_string(OUT_OF_CARD)).expect("json");
        assert!(
            out.is_empty(),
            "{name} at {width} px: out of their cards: {out:?}"
        );
        let bad: Vec<String> = serde_json::from_str(&page.eval_string(READER_CHECK)).expect("json");
        assert!(bad.is_empty(), "{name} at {width} px reads: {bad:#?}");
        if let Ok(png) = page.screenshot() {
            let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
                .join(format!("dashboard-{name}-{width}.png"));
            let _ = std::fs::write(&out, png);
            eprintln!("screenshot: {}", out.display());
        }
    }
    page.eval_string("document.body.innerText")
}

/// The x tick labels of the inline SVG chart `selector`: its numeric texts of the lowest row.
fn x_ticks(page: &Page, selector: &str) -> Vec<String> {
    serde_json::from_str(&page.eval_string(&format!(
        "const texts = [...document.querySelector({}).querySelectorAll('text')]
           .filter(t => /^[\\d,.]+$/.test(t.textContent.trim()))
           .map(t => [Number(t.getAttribute('y')), t.textContent.trim()]);
         const bottom = Math.max(...texts.map(t => t[0]));
         JSON.stringify(texts.filter(t => t[0] > bottom - 3).map(t => t[1]))",
        json!(selector)
    )))
    .expect("json")
}

/// Fills the form for regional traffic only, `iterations` × 1e4 passages, and submits it.
fn submit_regional_job(page: &Page, name: &str, iterations: u32) {
    let set = |id: &str, v: &str| {
        page.eval(&format!(
            "document.getElementById({}).value = {}; 'ok'",
            json!(id),
            json!(v)
        ))
        .expect("fill the form");
    };
    set("f-name", name);
    set("f-share-freight", "0");
    set("f-share-regional", "1");
    set("f-share-ice", "0");
    set("f-iterations", &iterations.to_string());
    set("f-passes", "10000");
    page.eval("document.getElementById('submit').click(); 'ok'")
        .expect("submit");
}

#[test]
fn dashboard_in_a_real_browser() {
    let Some(page) = Page::open() else { return };
    let app = App::start();

    // The job list with the form, filled with the engine's defaults.
    page.goto(&format!("{}/", app.base));
    page.wait_true(
        "document.body.dataset.jobsLoaded === '0' && document.getElementById('f-iterations').value === '10'",
        "the job list and the form defaults",
    );
    assert_eq!(
        page.eval_string("document.getElementById('f-share-freight').value"),
        "0.44"
    );

    // A wrong value: the service's 422 is shown next to the field it names.
    page.eval(
        "document.getElementById('f-iterations').value = '0';
         document.getElementById('submit').click(); 'ok'",
    )
    .expect("submit");
    page.wait_true(
        "document.getElementById('f-iterations').getAttribute('aria-invalid') === 'true'",
        "the iterations field error",
    );
    let message =
        page.eval_string("document.querySelector('[data-error-for=\"iterations\"]').textContent");
    assert!(
        message.contains("10000"),
        "names the allowed range: {message}"
    );
    assert_eq!(page.url(), format!("{}/", app.base), "stayed on the form");
    // The browser logs the refused request itself; that is the only error allowed here.
    let expected_422 = page.take_expected(|t| t.contains("422") && t.contains("/v1/jobs"));
    assert!(expected_422 <= 1);
    // Shares that sum to 1.46 as typed: the message says 1.46, not 1.4600000000000002.
    page.eval(
        "document.getElementById('f-iterations').value = '3';
         document.getElementById('f-share-regional').value = '0.5';
         document.getElementById('f-share-ice').value = '0.52';
         document.getElementById('submit').click(); 'ok'",
    )
    .expect("submit");
    page.wait_true(
        "document.querySelector('[data-error-for=\"traffic\"]').textContent.includes('sum to 1')",
        "the traffic error",
    );
    let message =
        page.eval_string("document.querySelector('[data-error-for=\"traffic\"]').textContent");
    assert!(message.contains("(got 1.46)"), "{message}");
    // The tuning of a lumped absorber, hidden without a damper, is refused out of range next
    // to its own field, with the range.
    assert_eq!(
        page.eval("document.getElementById('tuning-field').checkVisibility()")
            .expect("visible?"),
        Value::Bool(false),
        "no tuning field without a damper"
    );
    page.eval(
        "document.getElementById('f-share-freight').value = '0.44';
         document.getElementById('f-share-regional').value = '0.16';
         document.getElementById('f-share-ice').value = '0.4';
         const d = document.getElementById('f-damper');
         d.value = 'lumped_mass'; d.dispatchEvent(new Event('change'));
         document.getElementById('f-tuning').value = '50';
         document.getElementById('submit').click(); 'ok'",
    )
    .expect("submit");
    page.wait_true(
        "document.getElementById('f-tuning').getAttribute('aria-invalid') === 'true'",
        "the tuning field error",
    );
    let message = page
        .eval_string("document.querySelector('[data-error-for=\"track.tuning_hz\"]').textContent");
    // Beside its field, without the field's path in front.
    assert!(
        message.starts_with("must be ") && message.contains("100") && message.contains("5000"),
        "names the allowed range: {message}"
    );
    assert_eq!(
        page.eval_string("document.querySelector('label[for=\"f-tuning\"]').textContent")
            .split(' ')
            .take(3)
            .collect::<Vec<_>>()
            .join(" "),
        "Absorber tuning (Hz;"
    );
    assert_eq!(
        page.take_expected(|t| t.contains("422") && t.contains("/v1/jobs")),
        2
    );
    // The absorber's elastomer temperature, shown with a damper, is refused out of range next
    // to its own field, with the range; hidden without a damper.
    assert_eq!(
        page.eval("document.getElementById('temperature-field').checkVisibility()")
            .expect("visible?"),
        Value::Bool(true),
        "the temperature field with a damper"
    );
    page.eval(
        "document.getElementById('f-tuning').value = '';
         document.getElementById('f-temperature').value = '75';
         document.getElementById('submit').click(); 'ok'",
    )
    .expect("submit");
    page.wait_true(
        "document.getElementById('f-temperature').getAttribute('aria-invalid') === 'true'",
        "the temperature field error",
    );
    let message = page.eval_string(
        "document.querySelector('[data-error-for=\"track.elastomer_temperature_c\"]').textContent",
    );
    assert!(
        message.starts_with("must be ") && message.contains("-40") && message.contains("60"),
        "names the allowed range: {message}"
    );
    assert_eq!(
        page.take_expected(|t| t.contains("422") && t.contains("/v1/jobs")),
        1
    );
    page.eval(
        "document.getElementById('f-temperature').value = '';
         const d = document.getElementById('f-damper');
         d.value = 'none'; d.dispatchEvent(new Event('change')); 'ok'",
    )
    .expect("no damper");
    assert_eq!(
        page.eval("document.getElementById('temperature-field').checkVisibility()")
            .expect("visible?"),
        Value::Bool(false),
        "no temperature field without a damper"
    );

    // A correct job from the form: regional traffic only, 3 short iterations.
    submit_regional_job(&page, "from the browser", 3);
    page.wait_true(
        "document.body.dataset.page === 'job'",
        "the job page after submitting",
    );
    page.wait_true(
        "document.body.dataset.finished === 'succeeded'",
        "the job to finish on its page",
    );
    let id = page.url().rsplit('/').next().expect("id").to_string();
    let job = app.wait_finished(&id);
    assert_eq!(job["name"], "from the browser");
    assert_eq!(job["progress"]["iteration"], 3);

    // Every chart rendered as inline SVG, the live ones at the final iteration.
    let charts: Value = serde_json::from_str(&page.eval_string(
        "JSON.stringify([...document.querySelectorAll('figure.chart')].map(f => ({
            id: f.id, rendered: f.dataset.rendered, iteration: f.dataset.iteration,
            lines: f.querySelectorAll('.plot svg polyline[stroke-width=\"2\"]').length,
            width: f.querySelector('.plot svg') ? f.querySelector('.plot svg').getBoundingClientRect().width : 0
        })))",
    ))
    .expect("json");
    let charts = charts.as_array().expect("array");
    assert_eq!(charts.len(), 6, "{charts:?}");
    for (c, curves) in charts.iter().zip([2 + 3, 3, 2, 2, 2, 2]) {
        assert_eq!(c["rendered"], "1", "{c}");
        assert_eq!(c["lines"], 2 * curves, "{c}");
        assert!(
            c["width"].as_f64().unwrap_or(0.0) > 300.0,
            "drawn at size: {c}"
        );
        if c["id"] != "chart-receptance" && c["id"] != "chart-decay" {
            assert_eq!(c["iteration"], "3", "{c}");
        }
    }
    assert_eq!(
        page.eval_string("document.getElementById('job-status').textContent"),
        "succeeded"
    );
    let limit_route = assert_limit_shown(&page, &app, &id, &[]);
    // The job page reads as a user reads it: its settings named, the passages as counts.
    let text = check_reading(&page, "job");
    let progress = page.eval_string("document.getElementById('job-progress-text').textContent");
    assert_eq!(
        progress,
        "iteration 3 of 3 · 30,000 of 30,000 wheel passages"
    );
    let spec: Value = serde_json::from_str(&page.eval_string(
        "JSON.stringify(Object.fromEntries([...document.querySelectorAll('#job-spec dd')].map(d => [d.dataset.spec, d.textContent])))",
    ))
    .expect("json");
    assert_eq!(spec["Iterations"], "3", "{spec}");
    assert_eq!(spec["Wheel passages per iteration"], "10,000", "{spec}");
    assert_eq!(spec["Rail damper"], "none", "{spec}");
    assert!(
        spec["Roughness seed"]
            .as_str()
            .is_some_and(|v| v.parse::<u64>().is_ok()),
        "{spec}"
    );
    assert!(text.contains("regional 100 %"), "{text}");

    // A job followed live from its page. A long job holds the only worker, so the followed
    // job is certainly still queued when its page opens and subscribes; cancelling the long
    // job then lets it run while the page watches. Every iteration must reach the page, in
    // order, over the event stream.
    let blocker = app.submit(&named_job("blocker", 1000));
    let live = app.submit(&named_job("followed live", 4));
    page.goto(&format!("{}/ui/jobs/{live}", app.base));
    page.wait_true(
        "document.body.dataset.status === 'queued'
         && document.querySelectorAll('figure.chart[data-rendered=\"1\"]').length === 6",
        "the queued job's page with its initial charts",
    );
    page.eval(
        "window.__seen = { iteration: [document.body.dataset.iteration], status: [document.body.dataset.status] };
         new MutationObserver((records) => {
           for (const r of records) {
             const key = r.attributeName === 'data-iteration' ? 'iteration' : 'status';
             window.__seen[key].push(document.body.getAttribute(r.attributeName));
           }
         }).observe(document.body, { attributes: true, attributeFilter: ['data-iteration', 'data-status'] });
         'ok'")
    .expect("observer");
    // 202 while it runs (200 had the worker not claimed it yet: either way it stops).
    let cancelled = app.post(&format!("/v1/jobs/{blocker}/cancel"));
    assert!(matches!(cancelled, 200 | 202), "{cancelled}");
    page.wait_true(
        "document.body.dataset.finished === 'succeeded' && document.getElementById('chart-roughness').dataset.iteration === '4'",
        "the live job to finish with its charts",
    );
    let seen: Value =
        serde_json::from_str(&page.eval_string("JSON.stringify(window.__seen)")).expect("json");
    let mut iterations: Vec<u64> = seen["iteration"]
        .as_array()
        .expect("array")
        .iter()
        .filter_map(|v| v.as_str()?.parse().ok())
        .collect();
    assert!(
        iterations.windows(2).all(|w| w[1] >= w[0]),
        "progress never goes back: {iterations:?}"
    );
    iterations.dedup();
    assert_eq!(iterations, [0, 1, 2, 3, 4], "every iteration shown live");
    let statuses = seen["status"].as_array().expect("array");
    assert!(statuses.contains(&json!("running")), "{statuses:?}");
    assert_eq!(statuses.last(), Some(&json!("succeeded")), "{statuses:?}");

    // Back on the list, both jobs show as succeeded.
    page.goto(&format!("{}/", app.base));
    page.wait_true(
        "document.querySelectorAll('#job-table tr[data-status=\"succeeded\"]').length === 2",
        "the list to show both jobs succeeded",
    );
    let text = check_reading(&page, "home");
    assert!(text.contains("jobs submitted alone (3)"), "{text}");
    if !limit_route {
        page.take_expected(limit_404);
    }
    page.assert_no_problems();

    // A job id that names no job: the page says so, with no "loading" badge and no charts.
    page.goto(&format!(
        "{}/ui/jobs/00000000-0000-4000-8000-000000000000",
        app.base
    ));
    page.wait_true(
        "document.body.dataset.status === 'missing'",
        "the missing job's page",
    );
    assert_eq!(
        page.eval_string("document.getElementById('job-status').textContent"),
        "not found"
    );
    assert_eq!(
        page.eval("document.querySelector('section.charts').checkVisibility()")
            .expect("visible?"),
        Value::Bool(false)
    );
    assert!(
        page.eval_string("document.getElementById('job-error').textContent")
            .starts_with("No job has this id")
    );
    check_reading(&page, "missing-job");
    assert_eq!(page.take_expected(|t| t.contains("404")), 1);
    page.assert_no_problems();
}

#[test]
fn dashboard_with_a_token_in_a_real_browser() {
    let Some(page) = Page::open() else { return };
    let app = App::start_with(|cfg| {
        cfg.api.api_token = Some(ApiToken::new("dashboard-test-token"));
        cfg.api.protect_reads = true;
    });
    // Without the token the page loads but its data requests are refused: it says so.
    page.goto(&format!("{}/", app.base));
    page.wait_true(
        "!document.getElementById('auth-error').hidden",
        "the token banner",
    );
    let refused = page.take_expected(|t| t.contains("401"));
    assert!(refused >= 1, "the refused list request was seen");
    page.assert_no_problems();
    // With the token typed in, the list loads and a job runs to the end on its page: the
    // charts and the event stream carry the token too.
    page.eval(
        "const t = document.getElementById('token');
         t.value = 'dashboard-test-token';
         t.dispatchEvent(new Event('change')); 'ok'",
    )
    .expect("token");
    page.wait_true(
        "document.body.dataset.jobsLoaded === '0' && document.getElementById('auth-error').hidden",
        "the list with the token",
    );
    // Requests of the 2 s list refresh (jobs and studies) that were in flight before the
    // token was set.
    page.take_expected(|t| {
        t.contains("401") && (t.contains("/v1/jobs?limit") || t.contains("/v1/studies?limit"))
    });
    submit_regional_job(&page, "with a token", 2);
    page.wait_true(
        "document.body.dataset.finished === 'succeeded'
         && document.getElementById('chart-force').dataset.iteration === '2'
         && document.querySelectorAll('figure.chart[data-rendered=\"1\"]').length === 6",
        "the job to finish with every chart, under --protect-reads",
    );
    let id = page.url().rsplit('/').next().expect("id").to_string();
    let limit_route = assert_limit_shown(
        &page,
        &app,
        &id,
        &[("authorization", "Bearer dashboard-test-token")],
    );
    // A list refresh sent just before the token was set may answer 401 after the first
    // authorised one; every other request must have succeeded.
    page.take_expected(|t| t.contains("401") && t.contains("/v1/jobs?limit"));
    if !limit_route {
        page.take_expected(limit_404);
    }
    page.assert_no_problems();
}

/// The robust fields of the guided forms: site temperatures as "°C:weight" pairs, a stiffness
/// tolerance, samples and the statistic make the study's (and the optimisation's) `robust`
/// input; a negative weight is refused beside the temperatures (unfolded) with the service's
/// message; the freight share is among the fields a study may vary.
#[test]
fn the_guided_forms_robust_fields_build_the_robust_input_and_show_its_errors() {
    let Some(page) = Page::open() else { return };
    let app = App::start();
    page.goto(&format!("{}/", app.base));
    page.wait_true(
        "document.body.dataset.formsReady === '1'",
        "the guided forms",
    );
    let set = |prefix: &str| {
        page.eval(&format!(
            "const set = (id, v) => {{ const e = document.getElementById(id); e.value = v;
               e.dispatchEvent(new Event('input')); e.dispatchEvent(new Event('change')); }};
             set('{prefix}-temperatures', '-1:31, 20:31'); set('{prefix}-stiffness-tolerance', '0.1');
             set('{prefix}-samples', '2'); set('{prefix}-statistic', 'worst'); 'ok'"
        ))
        .expect("the robust fields");
    };
    let want = json!({
        "temperatures": [
            { "temperature_c": -1, "weight": 31 },
            { "temperature_c": 20, "weight": 31 }
        ],
        "tolerances": { "elastomer_stiffness": { "uniform": { "plus_minus": 0.1 } } },
        "samples": 2,
        "statistic": "worst"
    });
    let sent = |box_id: &str| -> Value {
        serde_json::from_str(
            &page.eval_string(&format!("document.getElementById('{box_id}').value")),
        )
        .expect("the form's JSON")
    };
    assert!(
        sent("f-study").get("robust").is_none(),
        "no robust input by default"
    );
    set("s");
    assert_eq!(sent("f-study")["robust"], want);
    set("o");
    assert_eq!(sent("f-optimisation")["robust"], want);
    let axes = page
        .eval_string("[...document.getElementById('s-axis').options].map(o => o.value).join(' ')");
    assert!(axes.contains("traffic.freight_share"), "{axes}");
    page.eval(
        "const t = document.getElementById('s-temperatures'); t.value = '5:-1';
         t.dispatchEvent(new Event('input'));
         document.getElementById('study-form').requestSubmit(); 'ok'",
    )
    .expect("a bad weight");
    page.wait_true(
        "document.getElementById('s-temperatures').getAttribute('aria-invalid') === 'true'",
        "the error beside the temperatures",
    );
    assert_eq!(
        page.eval_string("String(document.getElementById('s-robust').open)"),
        "true"
    );
    let message = page.eval_string(
        "document.querySelector('#study-form [data-error-for=\"robust.temperatures\"]').textContent",
    );
    assert!(message.contains("≥ 0"), "{message}");
    assert_eq!(page.take_expected(|t| t.contains("422")), 1);
    // A small robust study from the JSON box: its page shows each cell's robust line.
    let study = json!({
        "name": "robust browser study",
        "base": {
            "track": { "damper": "lumped_mass", "clip_length_m": 0 },
            "traffic": [{ "train": "freight", "share": 1.0 }],
            "iterations": 1,
            "passes_per_iteration": 1000
        },
        "axes": [{ "path": "track.tuning_hz", "values": [900] }],
        "seeds": [1, 2],
        "baseline": { "set": { "track.damper": "none", "track.tuning_hz": null } },
        "robust": { "temperatures": [{ "temperature_c": 0, "weight": 1 }, { "temperature_c": 30, "weight": 1 }] }
    });
    page.eval(&format!(
        "document.getElementById('f-study').value = {}; \
         document.getElementById('study-form').requestSubmit(); 'ok'",
        json!(study.to_string())
    ))
    .expect("submit the robust study");
    page.wait_true(
        "[...document.querySelectorAll('#results-table td .robust')].some(s => s.textContent.includes('robust (expected, 2 conditions): ') && s.textContent.includes('conditions '))",
        "the robust lines of the results",
    );
    page.assert_no_problems();
}

/// The study pages: a bad study in the form shows the service's field error; a study submitted
/// from the form runs to the end on its page, which shows its progress, the results table (one
/// row per point) and the metric charts, following the study's event stream; the list on `/`
/// shows it.
#[test]
fn study_pages_in_a_real_browser() {
    let Some(page) = Page::open() else { return };
    let app = App::start();
    page.goto(&format!("{}/", app.base));
    let fill = |study: &Value| {
        page.eval(&format!(
            "document.getElementById('f-study').value = {}; \
             document.getElementById('study-form').requestSubmit(); 'ok'",
            json!(study.to_string())
        ))
        .expect("submit the study form");
    };
    page.wait_true(
        "document.body.dataset.formsReady === '1'",
        "the guided forms",
    );
    // The guided form: the field varied is picked from the numeric fields, named with its
    // unit; a value out of its range is refused beside the values, with the range.
    page.eval(
        "const a = document.getElementById('s-axis'); a.value = 'track.tuning_hz'; a.dispatchEvent(new Event('change'));
         const v = document.getElementById('s-values'); v.value = '50, 800'; v.dispatchEvent(new Event('input'));
         document.getElementById('study-form').requestSubmit(); 'ok'",
    )
    .expect("the guided study");
    page.wait_true(
        "document.getElementById('s-values').getAttribute('aria-invalid') === 'true'",
        "the error beside the values",
    );
    let message = page.eval_string(
        "document.querySelector('#study-form [data-error-for=\"axes[0].values\"]').textContent",
    );
    assert!(
        message.starts_with("Absorber tuning: ")
            && message.contains("100")
            && message.contains("5000"),
        "{message}"
    );
    assert_eq!(
        page.eval_string("document.getElementById('s-values-label').textContent"),
        "Values (Hz), comma-separated"
    );
    let axes = page.eval_string(
        "[...document.getElementById('s-axis').options].map(o => o.textContent).join(' | ')",
    );
    assert!(
        axes.contains("Absorber tuning (Hz)")
            && axes.contains("Sleeper spacing (m)")
            && !axes.contains("Rail pads"),
        "numeric fields only, with units: {axes}"
    );
    let sent: Value =
        serde_json::from_str(&page.eval_string("document.getElementById('f-study').value"))
            .expect("the form's JSON");
    assert_eq!(
        sent["axes"][0],
        json!({ "path": "track.tuning_hz", "values": [50, 800] })
    );
    assert_eq!(
        sent["baseline"],
        json!({ "set": { "track.damper": "none", "track.tuning_hz": null } })
    );
    assert_eq!(page.take_expected(|t| t.contains("422")), 1);
    let mut study = json!({
        "name": "browser study",
        "base": {
            "traffic": [{ "train": "regional", "share": 1.0 }],
            "iterations": 2,
            "passes_per_iteration": 1e4
        },
        "axes": [{ "path": "track.padz", "values": ["soft", "stiff"] }],
        "seeds": 2
    });
    fill(&study);
    page.wait_true(
        "document.querySelector('[data-error-for=\"study\"]').textContent.startsWith('axes[0].path')",
        "the field error of a bad study",
    );
    let refused = page.take_expected(|t| t.contains("422"));
    assert!(refused >= 1, "the refused submission was seen");
    study["axes"][0]["path"] = json!("track.pads");
    fill(&study);
    page.wait_true(
        "document.body.dataset.page === 'study' && document.body.dataset.finished === 'succeeded'
         && document.querySelectorAll('#results-table tbody tr').length === 3
         && document.querySelectorAll('#study-charts figure[data-rendered=\"1\"]').length === 7",
        "the study to finish with its table and charts (4 metrics, 3 paired differences)",
    );
    // The stiff point's cells show the paired difference from the baseline with its 95 %
    // interval; the band is the band most seeds peak in with their count; the decay rate
    // (the same for every seed) has no interval; the legend explains the marks.
    let cell = |kind: &str| {
        page.eval_string(&format!(
            "document.querySelector('#results-table tbody tr[data-point=\"1\"] td[data-kind=\"{kind}\"]').textContent"
        ))
    };
    let seeded = cell("seeded");
    assert!(
        seeded.contains("Δ ") && seeded.contains('[') && seeded.contains(", "),
        "{seeded}"
    );
    assert!(cell("band").contains("/2 seeds)"), "{}", cell("band"));
    assert!(
        !cell("deterministic").contains('['),
        "{}",
        cell("deterministic")
    );
    assert!(
        page.eval_string("document.getElementById('results-legend').textContent")
            .contains("95 % interval")
    );
    assert_eq!(
        page.eval_string("document.getElementById('study-progress-text').textContent"),
        "8 of 8 iterations, 6 runs in 4 jobs"
    );
    // At a laptop's 1400 px the page reads at a glance: no page-wide horizontal scroll bar
    // (a wide results table scrolls inside its card), and a baseline row shows its settings.
    page.set_viewport(1400, 900).expect("a 1400 px viewport");
    page.wait_true(
        "window.innerWidth === 1400
         && document.documentElement.scrollWidth <= document.documentElement.clientWidth",
        "the study page fits 1400 px without a page-wide scroll bar",
    );
    let baseline = page.eval_string(
        "[...document.querySelectorAll('#results-table tbody tr.baseline')]
            .map((tr) => tr.children[1].textContent).sort().join(',')",
    );
    // One baseline serves both pads here: it keeps the base spec's.
    assert_eq!(
        baseline, "as the base spec",
        "the baseline shows its settings, not a dash"
    );
    // The page followed the study's event stream (it does not poll the study on a timer).
    let (_, _, metrics) = app.get("/metrics");
    let streams: u64 = metrics
        .lines()
        .filter(|l| {
            l.starts_with("railwear_http_requests_total{")
                && l.contains("route=\"/v1/studies/{id}/events\"")
        })
        .filter_map(|l| l.rsplit(' ').next().and_then(|v| v.parse::<u64>().ok()))
        .sum();
    assert!(
        streams >= 1,
        "the study page opened its event stream: {metrics}"
    );
    // The columns are named for a reader, with units; the runs are listed with their
    // points' settings; the page fits a laptop and a phone.
    let heads = page.eval_string(
        "[...document.querySelectorAll('#results-table thead th')].map(t => t.textContent).join(' | ')",
    );
    assert!(
        heads.starts_with("Point | Rail pads | Runs | Absorber natural frequency (Hz) | Peak growth rate (10⁻⁶ per wheel passage) | "),
        "{heads}"
    );
    assert!(
        heads.contains("Track decay rate, 500–2000 Hz (dB/m)"),
        "{heads}"
    );
    let runs = page.eval_string(
        "[...document.querySelectorAll('#runs-table tbody tr')].map(r => r.children[0].textContent + ': ' + r.children[1].textContent + ' ' + r.dataset.status).join(' | ')",
    );
    // Four jobs: the soft point is the base spec, which the baseline shares.
    assert_eq!(runs.matches("succeeded").count(), 4, "{runs}");
    assert!(
        runs.contains("point 1, seed ") && runs.contains(": Rail pads stiff succeeded"),
        "{runs}"
    );
    assert!(
        page.eval_string("document.getElementById('results-baseline').textContent")
            .starts_with("Δ is measured from the row's baseline — point 2: the base spec"),
    );
    check_reading(&page, "study");
    // The pads are drawn at their positions, ticked at whole numbers only.
    let ticks = x_ticks(
        &page,
        "#study-charts figure[data-chart=\"peak_growth_per_pass.svg\"] svg",
    );
    assert_eq!(ticks, ["0", "1"], "the soft and the stiff point");
    // One curve (mean over seeds) plus its legend sample per chart; bars have no legend.
    let lines = page.eval_string(
        "String(document.querySelector('#study-charts figure[data-metric=\"peak_growth_per_pass\"] svg')
            .querySelectorAll('polyline[stroke-width=\"2\"]').length)",
    );
    assert_eq!(
        lines, "4",
        "1 curve + 1 legend sample + 2 spread bars (the baseline has no axis value)"
    );
    // A run's page is titled by its study, its point's settings and its seed.
    let run = page.eval_string(
        "document.querySelector('#runs-table tbody tr a[href^=\"/ui/jobs/\"]').getAttribute('href')",
    );
    page.goto(&format!("{}{run}", app.base));
    page.wait_true(
        "document.body.dataset.finished === 'succeeded' && document.getElementById('job-name').textContent.startsWith('browser study · ')",
        "the run's page with its title",
    );
    let title = page.eval_string("document.getElementById('job-name').textContent");
    assert!(
        title.contains("Rail pads ") && title.contains(" · seed "),
        "{title}"
    );
    check_reading(&page, "study-run");
    page.goto(&format!("{}/", app.base));
    page.wait_true(
        "document.querySelectorAll('#study-table tr[data-status=\"succeeded\"]').length === 1",
        "the study in the list",
    );
    check_reading(&page, "home-study");
    page.assert_no_problems();
}

/// The optimisation page live: a bad spec from the form shows its field error; a good one
/// opens its page, which follows the search (evaluations, the best point, the convergence
/// and per-variable charts) until it ends; the list on the front page shows it.
#[test]
fn optimisation_page_in_a_real_browser() {
    let Some(page) = Page::open() else { return };
    let app = App::start_with(|c| c.workers = 2);
    page.goto(&format!("{}/", app.base));
    let fill = |o: &Value| {
        page.eval(&format!(
            "document.getElementById('f-optimisation').value = {}; \
             document.getElementById('optimisation-form').requestSubmit(); 'ok'",
            json!(o.to_string())
        ))
        .expect("submit the optimisation form");
    };
    page.wait_true(
        "document.body.dataset.formsReady === '1'",
        "the guided forms",
    );
    // The guided form: a budget out of range is refused beside the budget, with the range;
    // the objective and constraint are offered by their names with units.
    page.eval(
        "const b = document.getElementById('o-budget'); b.value = '0'; b.dispatchEvent(new Event('input'));
         const c = document.getElementById('o-constraint'); c.value = 'decay_rate_500_2000_db_per_m'; c.dispatchEvent(new Event('change'));
         document.getElementById('o-cmin').value = '0.1'; document.getElementById('o-cmin').dispatchEvent(new Event('input'));
         document.getElementById('optimisation-form').requestSubmit(); 'ok'",
    )
    .expect("the guided optimisation");
    page.wait_true(
        "document.getElementById('o-budget').getAttribute('aria-invalid') === 'true'",
        "the error beside the budget",
    );
    let message = page.eval_string(
        "document.querySelector('#optimisation-form [data-error-for=\"budget\"]').textContent",
    );
    assert!(
        message.contains("from 1 to ") && message.contains("got 0"),
        "{message}"
    );
    assert_eq!(
        page.eval_string("document.getElementById('o-cmin-label').textContent"),
        "at least (dB/m)"
    );
    // A train's pass-by noise is offered as a constraint (the ε-constraint of docs/noise.md),
    // by its name, train and unit.
    let noise = page.eval_string(
        "const n = Array.from(document.getElementById('o-constraint').options) \
           .find((o) => o.value === 'noise_passby_at_fitting_dba.freight'); \
         n ? n.textContent : 'missing'",
    );
    assert!(
        noise.contains("freight") && noise.contains("dB(A)"),
        "{noise}"
    );
    let objective =
        page.eval_string("document.getElementById('o-objective').selectedOptions[0].textContent");
    assert_eq!(
        objective,
        "Peak corrugation growth rate (10⁻⁶ per wheel passage)"
    );
    let sent: Value =
        serde_json::from_str(&page.eval_string("document.getElementById('f-optimisation').value"))
            .expect("the form's JSON");
    assert_eq!(
        sent["constraints"],
        json!([{ "metric": "decay_rate_500_2000_db_per_m", "min": 0.1 }])
    );
    assert_eq!(sent["variables"][0]["path"], "track.tuning_hz");
    assert_eq!(page.take_expected(|t| t.contains("422")), 1);
    let mut o = crate::optimisations::tiny_optimisation();
    o["variables"][0]["path"] = json!("track.tuning_hx");
    fill(&o);
    page.wait_true(
        "document.querySelector('[data-error-for=\"optimisation\"]').textContent.startsWith('variables[0].path')",
        "the field error of a bad optimisation",
    );
    assert!(page.take_expected(|t| t.contains("422")) >= 1);
    o["variables"][0]["path"] = json!("track.tuning_hz");
    fill(&o);
    // Live: the page shows the first generation's evaluations while the search runs on.
    page.wait_true(
        "document.body.dataset.page === 'optimisation' && Number(document.body.dataset.evaluations) >= 2",
        "the first evaluations on the optimisation page",
    );
    page.wait_true(
        "document.body.dataset.finished === 'succeeded'
         && document.querySelectorAll('#evaluations-table tbody tr').length === 4
         && document.querySelectorAll('#opt-charts figure[data-rendered=\"4\"]').length === 2",
        "the optimisation to finish with its 4 evaluations and 2 charts",
    );
    // The finished search says what it found, in the variables' names and units.
    page.wait_true(
        "document.getElementById('opt-comparison').dataset.comparison === 'baseline'",
        "the comparison with the baseline",
    );
    let best = page.eval_string("document.getElementById('opt-best').textContent");
    assert!(
        best.starts_with("Best feasible point found (evaluation ")
            && best.contains(" of 4): Absorber tuning ")
            && best.contains(" Hz → Peak corrugation growth rate ")
            && best.ends_with(" × 10⁻⁶ per wheel passage"),
        "{best}"
    );
    // Its settings: the variable's bounds, the constraint, the seeds, the baseline.
    let settings: Value = serde_json::from_str(&page.eval_string(
        "JSON.stringify(Object.fromEntries([...document.querySelectorAll('#opt-settings dd')].map(d => [d.dataset.setting, d.textContent])))",
    ))
    .expect("json");
    assert_eq!(
        settings["Absorber tuning"], "from 600 Hz to 1,400 Hz",
        "{settings}"
    );
    assert_eq!(
        settings["Constraints"], "Track decay rate, 500–2000 Hz ≥ 0.1 dB/m",
        "{settings}"
    );
    assert_eq!(settings["Seeds"], "1, 2", "{settings}");
    assert_eq!(
        settings["Baseline"], "Rail damper none, Absorber tuning default",
        "{settings}"
    );
    // The optimum against the baseline, as the result JSON has it.
    let (_, _, result) = app.get(&format!(
        "/v1/optimisations/{}/result",
        page.url().rsplit('/').next().expect("id")
    ));
    let result: Value = serde_json::from_str(&result).expect("json");
    let comparison = page.eval_string("document.getElementById('opt-comparison').textContent");
    assert!(
        comparison.starts_with(
            "Baseline (Rail damper none, Absorber tuning default): Peak corrugation growth rate "
        ),
        "{comparison}"
    );
    assert_eq!(
        comparison.contains("optimum − baseline Δ "),
        result["comparison"]["baseline"]["optimum_minus_baseline"].is_object(),
        "{comparison} for {result}"
    );
    // Each evaluation's constraint value is in the table, in its unit.
    let head = page.eval_string(
        "[...document.querySelectorAll('#evaluations-table thead th')].map(t => t.textContent).join(' | ')",
    );
    assert_eq!(
        head,
        "# | Generation | Absorber tuning (Hz) | Peak corrugation growth rate (10⁻⁶ per wheel passage) \
         | Constraint: Track decay rate, 500–2000 Hz (dB/m) | Feasible | Note"
    );
    let decay = result["evaluations"][0]["constraints"][0]
        .as_f64()
        .expect("a decay rate");
    let shown = page.eval_string(
        "document.querySelector('#evaluations-table tbody tr[data-index=\"0\"] td[data-constraint=\"0\"]').textContent",
    );
    assert_eq!(shown, railwear::chart::significant_tick(decay));
    // The batches are linked; the convergence chart counts evaluations in whole numbers.
    let batches = page.eval_string(
        "[...document.querySelectorAll('#opt-batches a')].map(a => a.textContent).join(', ')",
    );
    assert_eq!(
        batches, "batch 1, batch 2, baseline comparison",
        "two generations of two points, then the optimum against its baseline"
    );
    let ticks = x_ticks(
        &page,
        "#opt-charts figure[data-chart=\"convergence.svg\"] svg",
    );
    assert!(ticks.len() >= 2, "{ticks:?}");
    assert!(
        ticks.iter().all(|t| t.parse::<u32>().is_ok()),
        "whole evaluation numbers: {ticks:?}"
    );
    check_reading(&page, "optimisation");
    assert_eq!(
        page.eval_string(
            "String(document.querySelectorAll('#evaluations-table tbody tr.best').length)"
        ),
        "1"
    );
    // The convergence chart draws every evaluation and the best-so-far line.
    let svg = page.eval_string(
        "document.querySelector('#opt-charts figure[data-chart=\"convergence.svg\"] svg').outerHTML",
    );
    assert!(curve_lines(&svg) >= 1, "{svg}");
    // A batch study of the search: its baseline row is its first point at that point's own
    // tuning (not "no damper"), and the page says what the Δ columns compare with.
    page.eval("document.querySelector('#opt-batches a').click(); 'ok'")
        .expect("open batch 1");
    page.wait_true(
        "document.body.dataset.page === 'study' && document.body.dataset.finished === 'succeeded'
         && document.querySelectorAll('#results-table tbody tr').length === 2
         && Number(document.body.dataset.runs) === 4",
        "the batch study with its 2 points and its 4 runs",
    );
    let baseline = page.eval_string(
        "document.querySelector('#results-table tbody tr.baseline').children[1].textContent",
    );
    assert!(
        baseline.ends_with(" Hz") && baseline.parse::<f64>().is_err(),
        "the baseline's own tuning: {baseline}"
    );
    let tuning: f64 = baseline
        .trim_end_matches(" Hz")
        .replace(',', "")
        .parse()
        .expect("a tuning");
    assert!((600.0..=1400.0).contains(&tuning), "{tuning}");
    let note = page.eval_string("document.getElementById('results-baseline').textContent");
    assert!(
        note.contains("point 0, one of the study's own points (Absorber tuning ")
            && note.contains("not a track without a damper"),
        "{note}"
    );
    assert_eq!(
        page.eval_string("document.getElementById('study-name').textContent"),
        "Batch 1 of “tiny optimisation”"
    );
    check_reading(&page, "batch-study");
    // One of its runs (1 iteration each): titled by its point, read as a user reads it.
    let run = page.eval_string(
        "document.querySelector('#runs-table tbody tr a[href^=\"/ui/jobs/\"]').getAttribute('href')",
    );
    page.goto(&format!("{}{run}", app.base));
    page.wait_true(
        "document.body.dataset.finished === 'succeeded'
         && document.querySelectorAll('figure.chart[data-rendered=\"1\"]').length === 6
         && document.getElementById('job-name').textContent.startsWith('tiny optimisation · Absorber tuning ')",
        "the batch run's page with its charts and its title",
    );
    let tuning = page.eval_string(
        "document.querySelector('#job-spec dd[data-spec=\"Absorber tuning (Hz)\"]').textContent",
    );
    assert!(
        tuning.parse::<f64>().is_ok() || tuning.contains(','),
        "{tuning}"
    );
    page.wait_true(
        "document.getElementById('job-study').textContent.includes('A run of batch 1 of “tiny optimisation” (point ')",
        "the run's study named as the batch it is",
    );
    check_reading(&page, "batch-run");
    page.goto(&format!("{}/", app.base));
    page.wait_true(
        "document.querySelectorAll('#optimisation-table tr[data-status=\"succeeded\"]').length === 1
         && document.querySelectorAll('#study-table tr[data-study-id]').length === 3",
        "the optimisation and its 3 studies (2 batches, the baseline comparison) in the lists",
    );
    let studies = page.eval_string(
        "[...document.querySelectorAll('#study-table tr[data-study-id] td:first-child')].map(t => t.textContent).sort().join(' | ')",
    );
    assert!(
        studies.contains("Batch 1 of “tiny optimisation”")
            && studies.contains("Batch 2 of “tiny optimisation”")
            && studies.contains("Baseline comparison of “tiny optimisation”"),
        "{studies}"
    );
    // The runs of the batches are not mixed with the jobs submitted alone, unless asked.
    let (_, _, jobs) = app.get("/v1/jobs?limit=50");
    let runs = serde_json::from_str::<Value>(&jobs).expect("json")["items"]
        .as_array()
        .map_or(0, Vec::len);
    assert!(runs >= 8, "{jobs}");
    page.wait_true(
        &format!("document.body.dataset.jobsLoaded === '{runs}'"),
        "the job list",
    );
    assert_eq!(page.eval_string("document.body.dataset.jobsShown"), "0");
    page.eval(
        "const f = document.getElementById('job-filter'); f.value = 'runs'; f.dispatchEvent(new Event('change')); 'ok'",
    )
    .expect("filter");
    page.wait_true(
        &format!("document.body.dataset.jobsShown === '{runs}'"),
        "every run listed",
    );
    let parents = page.eval_string(
        "[...document.querySelectorAll('#job-table td.parent')].map(t => t.textContent).join(' | ')",
    );
    assert!(
        parents.contains("Batch 1 of ") && !parents.contains("–"),
        "every run names its study: {parents}"
    );
    check_reading(&page, "home-optimisation");
    page.assert_no_problems();
}

/// The measured roughness page is a public shell (like the others, it carries no data) under
/// the pages' strict CSP, with nothing inline, and the index page links to it.
#[test]
fn roughness_page_is_served_with_its_csp() {
    let app = App::start_with(|cfg| {
        cfg.api.api_token = Some(ApiToken::new("csp-test-token"));
        cfg.api.protect_reads = true;
    });
    let (s, headers, body) = app.get_with("/ui/roughness", &[]);
    assert_eq!(s, 200, "{body}");
    let header = |name: &str| {
        headers
            .get(name)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_string()
    };
    assert!(header("content-type").starts_with("text/html"));
    assert_eq!(header("x-content-type-options"), "nosniff");
    let csp = header("content-security-policy");
    for part in [
        "default-src 'none'",
        "script-src 'self'",
        "style-src 'self'",
        "img-src 'self' data:",
        "connect-src 'self'",
        "frame-ancestors 'none'",
    ] {
        assert!(csp.contains(part), "{part} in {csp}");
    }
    assert!(!csp.contains("unsafe"), "{csp}");
    for id in [
        "upload-form",
        "r-file",
        "record-table",
        "cal-form",
        "cal-table",
    ] {
        assert!(body.contains(&format!("id=\"{id}\"")), "{id}");
    }
    // Nothing inline the CSP would refuse: one script, from this origin; no style attributes
    // or elements, no event-handler attributes.
    assert_eq!(body.matches("<script").count(), 1);
    assert!(body.contains("<script src=\"/ui/app.js\" defer></script>"));
    assert!(!body.contains("<style") && !body.contains(" style=") && !body.contains(" onclick="));
    let (_, _, index) = app.get_with("/", &[]);
    assert!(
        index.contains("href=\"/ui/roughness\""),
        "the index links to it"
    );
    // The records themselves stay behind the token.
    let (s, _, _) = app.get_with("/v1/roughness", &[]);
    assert_eq!(s, 401);
}

/// The measured roughness page in a real browser: the synthetic site record uploaded through
/// the file input shows with its facts and its chart (an `<img>` that decoded) and in the list
/// with its id; a bad file shows the line and column the service names, next to the form;
/// deleting the record empties the list. The calibration form is filled from the records (on a
/// service without calibrations it says so instead).
#[test]
fn roughness_page_in_a_real_browser() {
    let Some(page) = Page::open() else { return };
    let app = App::start();
    let calibrations = app.get("/v1/calibrations").0 != 404;
    page.goto(&format!("{}/ui/roughness", app.base));
    page.wait_true(
        "document.body.dataset.recordsLoaded === '0'",
        "the empty record list",
    );

    let site = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/roughness/synthetic-site.csv"
    );
    let upload = |path: &str| {
        page.upload("#r-file", path);
        page.eval("document.getElementById('upload-form').requestSubmit(); 'ok'")
            .expect("upload");
    };
    page.eval("document.getElementById('r-name').value = 'site A'; 'ok'")
        .expect("name");
    upload(site);
    page.wait_true("!!document.body.dataset.recordId
         && document.getElementById('record-chart').dataset.rendered === '1'
         && document.getElementById('record-chart').naturalWidth > 0
         && document.querySelector('#record-table tr[data-record-id=\"' + document.body.dataset.recordId + '\"]') !== null",
        "the uploaded record with its chart and its row in the list",
    );
    let id = page.eval_string("document.body.dataset.recordId");
    let (s, _, body) = app.get(&format!("/v1/roughness/{id}"));
    assert_eq!(s, 200, "{body}");
    let record: Value = serde_json::from_str(&body).expect("json");
    assert_eq!(record["name"], "site A");
    // The facts shown are the stored record's.
    let facts: Value = serde_json::from_str(&page.eval_string(
        "JSON.stringify(Object.fromEntries([...document.querySelectorAll('#record-facts dd')]
            .map(d => [d.dataset.fact, d.textContent])))",
    ))
    .expect("json");
    assert_eq!(facts["Name"], "site A");
    assert_eq!(facts["Id"], json!(id));
    let samples = record["samples"].as_u64().expect("samples").to_string();
    assert_eq!(
        facts["Samples"].as_str().map(|s| s.replace(',', "")),
        Some(samples),
        "grouped in thousands: {facts}"
    );
    let length = record["length_m"].as_f64().expect("length");
    assert_eq!(facts["Length"], json!(format!("{length:.3} m")));
    let exceedance = record["max_exceedance_db"].as_f64().expect("exceedance");
    let shown = facts["Max. exceedance of the ISO 3095 limit"]
        .as_str()
        .unwrap_or_default()
        .to_string();
    let sign = if exceedance > 0.0 { "+" } else { "" };
    assert!(
        shown.starts_with(&format!("{sign}{exceedance:.1} dB")),
        "{shown} for {exceedance}"
    );
    // The chart is the service's SVG at its own size (640 × 420), drawn at a readable width.
    let size = page.eval_string("const i = document.getElementById('record-chart');
         i.naturalWidth + 'x' + i.naturalHeight + ' ' + Math.round(i.getBoundingClientRect().width)",
    );
    let (natural, drawn) = size.split_once(' ').expect("size");
    assert_eq!(natural, "640x420");
    assert!(drawn.parse::<u32>().unwrap_or(0) >= 400, "{size}");
    // The list shows the id to paste into a job spec, and the calibration form offers it.
    assert_eq!(
        page.eval_string(&format!(
            "document.querySelector('#record-table tr[data-record-id={}] code.id').textContent",
            json!(id)
        )),
        id
    );
    assert_eq!(
        page.eval_string(
            "[...document.querySelectorAll('#c-before option, #c-after option')].map(o => o.value).filter(v => v).join(' ')"
        ),
        format!("{id} {id}")
    );
    let mut uploaded = vec![id.clone()];
    if calibrations {
        page.wait_true(
            "document.body.dataset.calibrations === '0' && !document.getElementById('cal-form').hidden",
            "the empty calibration list",
        );
        // The site 30 days later, then a calibration through the form: its K, its band table
        // and its chart are the service's, and it joins the list.
        upload(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/examples/roughness/synthetic-site-after.csv"
        ));
        page.wait_true(
            &format!(
                "!!document.body.dataset.recordId && document.body.dataset.recordId !== {}
                 && document.querySelectorAll('#c-after option[value]').length >= 2",
                json!(id)
            ),
            "the second record",
        );
        let after = page.eval_string("document.body.dataset.recordId");
        uploaded.push(after.clone());
        let traffic = r#"{"traffic": [{"train": "freight", "trains_per_day": 30}, {"train": "regional", "trains_per_day": 50}, {"train": "ice", "trains_per_day": 40}]}"#;
        page.eval(&format!(
            "document.getElementById('c-before').value = {};
             document.getElementById('c-after').value = {};
             document.getElementById('c-between').value = '30';
             document.getElementById('c-unit').value = 'days';
             document.getElementById('c-spec').value = {};
             document.getElementById('cal-form').requestSubmit(); 'ok'",
            json!(id),
            json!(after),
            json!(traffic)
        ))
        .expect("calibrate");
        page.wait_true(
            "!!document.body.dataset.calibrationId
             && document.getElementById('cal-chart').naturalWidth > 0
             && document.querySelectorAll('#band-table tbody tr').length === 7
             && document.body.dataset.calibrations === '1'",
            "the calibration with its chart, its bands and its row",
        );
        let cal = page.eval_string("document.body.dataset.calibrationId");
        let (s, _, body) = app.get(&format!("/v1/calibrations/{cal}"));
        assert_eq!(s, 200, "{body}");
        let fit: Value = serde_json::from_str(&body).expect("json");
        assert_eq!(fit["before"], json!(id));
        assert_eq!(fit["after"], json!(after));
        assert_eq!(fit["wheel_passages"], 30.0 * 4680.0);
        let first_band = page.eval_string(
            "document.querySelector('#band-table tbody tr td:nth-child(2)').textContent",
        );
        let measured = fit["bands"][0]["measured_growth_db"]
            .as_f64()
            .expect("band");
        assert_eq!(first_band, format!("{measured:.2}"));
    } else {
        page.wait_true(
            "document.body.dataset.calibrations === 'unavailable'
             && document.getElementById('cal-form').hidden
             && !document.getElementById('cal-unavailable').hidden",
            "the note that this service has no calibrations",
        );
        let refused = page.take_expected(|t| t.contains("404") && t.contains("/v1/calibrations"));
        assert!(refused >= 1, "the refused calibration list was seen");
    }
    check_reading(&page, "roughness");

    // A bad file: a displacement that is not a number on line 3, column 2. The service's
    // line and column are shown next to the form, and nothing is stored.
    let dir = tempfile::tempdir().expect("temp dir");
    let bad = dir.path().join("bad-site.csv");
    std::fs::write(&bad, "x [mm];z [µm]\n0,0;1,0\n0,5;1,2abc\n1,0;0,9\n").expect("write");
    upload(bad.to_str().expect("utf-8 path"));
    page.wait_true(
        "!document.getElementById('upload-error').hidden",
        "the bad file's problem",
    );
    assert_eq!(
        page.eval_string("document.querySelector('#upload-error .where').textContent"),
        "Line 3, column 2"
    );
    let detail = page.eval_string("document.querySelector('#upload-error .detail').textContent");
    assert!(
        !detail.is_empty() && !detail.starts_with("line "),
        "{detail}"
    );
    assert_eq!(
        page.eval_string(
            "document.getElementById('upload-error').dataset.line + ':' + document.getElementById('upload-error').dataset.column"
        ),
        "3:2"
    );
    let refused = page.take_expected(|t| t.contains("422") && t.contains("/v1/roughness"));
    assert!(refused >= 1, "the refused upload was seen");
    let (_, _, list) = app.get("/v1/roughness");
    let list: Value = serde_json::from_str(&list).expect("json");
    assert_eq!(
        list["items"].as_array().map(Vec::len),
        Some(uploaded.len()),
        "{list}"
    );

    // Deleting the records from their rows empties the list and closes the view.
    for (k, rid) in uploaded.iter().enumerate() {
        page.eval(&format!(
            "document.querySelector('#record-table tr[data-record-id={}] button.danger').click(); 'ok'",
            json!(rid)
        ))
        .expect("delete");
        page.wait_true(
            &format!(
                "document.body.dataset.recordsLoaded === '{}'",
                uploaded.len() - k - 1
            ),
            "the row gone after its delete",
        );
    }
    page.wait_true(
        "document.body.dataset.recordsLoaded === '0' && document.getElementById('record-view').hidden",
        "the list empty after the delete",
    );
    let (s, _, _) = app.get(&format!("/v1/roughness/{id}"));
    assert_eq!(s, 404);
    if !calibrations {
        page.take_expected(|t| t.contains("404") && t.contains("/v1/calibrations"));
    }
    page.assert_no_problems();
}

/// A page of another origin: a loopback HTTP server on its own ephemeral port answering
/// every request with one small HTML page (no script of its own; the test runs its calls in
/// it). Stops with the test process (its thread only accepts).
fn other_origin_site() -> String {
    let listener = std::net::TcpListener::bind("127.0.0.1:0").expect("a loopback port");
    let port = listener.local_addr().expect("its address").port();
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            let Ok(mut stream) = stream else { continue };
            std::thread::spawn(move || {
                use std::io::{Read, Write};
                // The request head (these are GETs without a body), then the page.
                let mut head = Vec::new();
                let mut byte = [0u8; 1];
                while !head.ends_with(b"\r\n\r\n") && stream.read(&mut byte).is_ok_and(|n| n == 1) {
                    head.push(byte[0]);
                }
                let body = "<!doctype html><html><head><title>another dashboard</title>\
                            <link rel=\"icon\" href=\"data:,\"></head><body>another origin</body></html>";
                let _ = write!(
                    stream,
                    "HTTP/1.1 200 OK\r\nContent-Type: text/html; charset=utf-8\r\n\
                     Content-Length: {}\r\nConnection: close\r\n\r\n{body}",
                    body.len()
                );
            });
        }
    });
    format!("http://127.0.0.1:{port}")
}

/// What a page of `origin`'s script gets from `base`: a GET of the job list and a JSON POST
/// (a preflighted request) of a job the service refuses by name. Either "ok LIST-STATUS
/// POST-STATUS FIELD" or "refused: MESSAGE" (the browser's TypeError when CORS does not let
/// the page read the answer).
fn cross_origin_calls(page: &Page, base: &str) -> String {
    page.eval(&format!(
        "window.__cors = null;
         (async () => {{
           try {{
             const list = await fetch({base} + '/v1/jobs?limit=1');
             const items = (await list.json()).items;
             const post = await fetch({base} + '/v1/jobs', {{
               method: 'POST', headers: {{ 'Content-Type': 'application/json' }},
               body: JSON.stringify({{ iterations: 0 }}) }});
             const problem = await post.json();
             window.__cors = 'ok ' + list.status + ' ' + Array.isArray(items) + ' ' + post.status + ' ' + problem.field
               + ' ' + post.headers.get('content-type');
           }} catch (e) {{
             window.__cors = 'refused: ' + e.name + ': ' + e.message;
           }}
         }})(); 'started'",
        base = json!(base)
    ))
    .expect("start the calls");
    page.wait_true("window.__cors !== null", "the cross-origin calls to end");
    page.eval_string("window.__cors")
}

/// CORS in a real browser: a page served from another local port calls the API with fetch.
/// A service that lists that origin (`--cors-origin`) answers its preflight and lets it read
/// the list and a 422 problem; a service without CORS (the default) and one that lists another
/// origin are refused by the browser, and send no CORS header at all.
#[test]
fn cross_origin_pages_call_the_api_only_when_allowed() {
    let Some(page) = Page::open() else { return };
    let origin = other_origin_site();
    let allowed = App::start_with(|c| c.api.cors_origins = vec![origin.clone()]);
    let closed = App::start();
    let elsewhere =
        App::start_with(|c| c.api.cors_origins = vec!["https://dash.example.org".to_string()]);
    page.goto(&format!("{origin}/"));
    assert_eq!(
        page.eval_string("document.body.textContent"),
        "another origin"
    );

    assert_eq!(
        cross_origin_calls(&page, &allowed.base),
        "ok 200 true 422 iterations application/problem+json"
    );
    // The refused submission is logged by the browser like any failed request.
    page.take_expected(|t| t.contains("422") && t.contains("/v1/jobs"));
    for app in [&closed, &elsewhere] {
        let out = cross_origin_calls(&page, &app.base);
        assert!(out.starts_with("refused: TypeError"), "{out}");
        // Chromium logs the blocked read ("... has been blocked by CORS policy") and its
        // failed load.
        let blocked = page.take_expected(|t| {
            t.contains(&app.base) && (t.contains("CORS") || t.contains("Failed to load resource"))
        });
        assert!(blocked >= 1, "the blocked call was logged");
    }
    page.assert_no_problems();

    // The preflight itself: answered for the allowed origin with its methods and headers,
    // without a token (it carries none); another origin's gets no CORS header at all.
    let preflight = |app: &App, from: &str| {
        app.send(
            Method::OPTIONS,
            "/v1/jobs",
            &[
                ("origin", from),
                ("access-control-request-method", "POST"),
                (
                    "access-control-request-headers",
                    "authorization,content-type",
                ),
            ],
            None,
        )
    };
    let (s, h, _) = preflight(&allowed, &origin);
    assert_eq!(s, 200);
    let header = |h: &reqwest::header::HeaderMap, name: &str| {
        h.get(name)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_ascii_lowercase()
    };
    assert_eq!(header(&h, "access-control-allow-origin"), origin);
    assert!(header(&h, "access-control-allow-methods").contains("post"));
    let allowed_headers = header(&h, "access-control-allow-headers");
    assert!(
        allowed_headers.contains("authorization") && allowed_headers.contains("content-type"),
        "{allowed_headers}"
    );
    for (app, from) in [
        (&allowed, "http://127.0.0.1:1"),
        (&elsewhere, origin.as_str()),
    ] {
        let (_, h, _) = preflight(app, from);
        let cors: Vec<&str> = h
            .keys()
            .map(|k| k.as_str())
            .filter(|k| k.starts_with("access-control-"))
            .collect();
        assert!(cors.is_empty(), "{from}: {cors:?}");
    }
    // Without --cors-origin there is no CORS at all: a preflight is not a route (405).
    let (s, h, _) = preflight(&closed, &origin);
    assert_eq!(s, 405);
    assert!(h.get("access-control-allow-origin").is_none());
    // A simple GET from the allowed origin is marked for it.
    let (s, h, _) = allowed.get_with("/v1/jobs?limit=1", &[("origin", origin.as_str())]);
    assert_eq!(
        (s, header(&h, "access-control-allow-origin")),
        (200, origin)
    );
}
