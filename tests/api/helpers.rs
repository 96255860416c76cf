//! The test harness: `TestApp` runs the real router and workers on 127.0.0.1:0 with a temp
//! SQLite file; `Binary` runs the real `railwear serve` process for crash and SIGTERM tests.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use railwear::engine::context::ContextCache;
use railwear::engine::evolution::{Engine, IterationResult};
use railwear::engine::spec::parse_spec;
use railwear::service::config::ServeArgs;
use railwear::service::{Service, launch};
use serde_json::{Value, json};
use sqlx::sqlite::{SqliteConnectOptions, SqlitePool, SqlitePoolOptions};
use tokio_util::sync::CancellationToken;

/// Generous bound for anything a test waits for.
pub const WAIT: Duration = Duration::from_secs(90);

/// A small, fast job: one train, `iterations` iterations of 1e4 passages.
pub fn small_job(iterations: u32) -> Value {
    json!({
        "name": "test job",
        "traffic": [{ "train": "regional", "share": 1.0 }],
        "iterations": iterations,
        "passes_per_iteration": 1e4
    })
}

/// A running in-process service.
pub struct TestApp {
    /// `http://127.0.0.1:PORT`.
    pub base: String,
    /// `http://127.0.0.1:PORT` of the separate metrics listener (`metrics_bind`), if any.
    pub metrics_base: Option<String>,
    /// HTTP client.
    pub client: reqwest::Client,
    /// The SQLite file.
    pub db_path: PathBuf,
    /// Cancels the service.
    pub shutdown: CancellationToken,
    service: Option<Service>,
    _dir: tempfile::TempDir,
}

impl TestApp {
    /// Starts a service with the default settings (1 worker).
    pub async fn spawn() -> Self {
        Self::spawn_with(|_| {}).await
    }

    /// Starts a service with adjusted settings.
    pub async fn spawn_with(adjust: impl FnOnce(&mut ServeArgs)) -> Self {
        let dir = tempfile::tempdir().expect("temp dir");
        let db_path = dir.path().join("railwear.db");
        let mut cfg = ServeArgs::with_db(format!("sqlite://{}", db_path.display()));
        cfg.queue.poll_ms = 100;
        // The tests of one binary run side by side on a 2-core machine, and some start worker
        // processes. The on-demand pool's default niceness 19 yields to *every* nice-0 thread,
        // not only this service's job workers, so another test's job could stretch a 1 s
        // calibration past the 30 s request timeout (seen once in CI: a 408). The test
        // services therefore compute on demand at normal priority and allow 300 s per
        // request; the tests of the pool's own rules set what they check.
        cfg.admission.compute_nice = 0;
        cfg.api.request_timeout_secs = 300;
        adjust(&mut cfg);
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
            .await
            .expect("bind");
        let shutdown = CancellationToken::new();
        let service = launch(listener, cfg, shutdown.clone())
            .await
            .expect("launch");
        let base = format!("http://{}", service.addr().expect("an API address"));
        let metrics_base = service.metrics_addr().map(|a| format!("http://{a}"));
        Self {
            base,
            metrics_base,
            client: reqwest::Client::new(),
            db_path,
            shutdown,
            service: Some(service),
            _dir: dir,
        }
    }

    /// `base + path`.
    pub fn url(&self, path: &str) -> String {
        format!("{}{}", self.base, path)
    }

    /// GET, returning (status, content type, JSON body or Null).
    pub async fn get(&self, path: &str) -> (u16, String, Value) {
        let r = self.client.get(self.url(path)).send().await.expect("GET");
        split(r).await
    }

    /// GET, asked again while the answer is the documented 503 "busy" (a study's results
    /// before its track facts are computed: the service says to retry), bounded.
    pub async fn get_when_ready(&self, path: &str) -> (u16, String, Value) {
        let start = Instant::now();
        loop {
            let (s, ct, v) = self.get(path).await;
            if s != 503 || v["type"] != "urn:railwear:problem:busy" {
                return (s, ct, v);
            }
            assert!(start.elapsed() < WAIT, "{path} still busy: {v}");
            tokio::time::sleep(Duration::from_millis(200)).await;
        }
    }

    /// POST a JSON job.
    pub async fn submit(&self, body: &Value) -> (u16, String, Value) {
        let r = self
            .client
            .post(self.url("/v1/jobs"))
            .json(body)
            .send()
            .await
            .expect("POST");
        split(r).await
    }

    /// POST a raw body with a content type.
    pub async fn post_raw(
        &self,
        path: &str,
        content_type: Option<&str>,
        body: Vec<u8>,
    ) -> (u16, String, Value) {
        let mut req = self.client.post(self.url(path)).body(body);
        if let Some(ct) = content_type {
            req = req.header("content-type", ct);
        }
        split(req.send().await.expect("POST")).await
    }

    /// Submits and returns the new job's id.
    pub async fn submit_ok(&self, body: &Value) -> String {
        let (status, _, job) = self.submit(body).await;
        assert_eq!(status, 201, "{job}");
        job["id"].as_str().expect("id").to_string()
    }

    /// Polls the job until `pred` holds (bounded by [`WAIT`]); returns every state seen.
    pub async fn wait_job(&self, id: &str, pred: impl Fn(&Value) -> bool) -> Vec<Value> {
        let start = Instant::now();
        let mut seen = Vec::new();
        loop {
            let (status, _, job) = self.get(&format!("/v1/jobs/{id}")).await;
            assert_eq!(status, 200, "{job}");
            let done = pred(&job);
            seen.push(job);
            if done {
                return seen;
            }
            assert!(
                start.elapsed() < WAIT,
                "timed out waiting on job {id}: last {}",
                seen[seen.len() - 1]
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }

    /// Number of rows in `jobs`, read straight from the file.
    pub async fn job_rows(&self) -> i64 {
        let pool = open_pool(&self.db_path).await;
        let n: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM jobs")
            .fetch_one(&pool)
            .await
            .expect("count");
        pool.close().await;
        n
    }

    /// Cancels the service and waits for it to stop (bounded); returns the temp directory
    /// holding the database (deleted when dropped).
    pub async fn stop(mut self) -> tempfile::TempDir {
        self.shutdown.cancel();
        if let Some(s) = self.service.take() {
            tokio::time::timeout(WAIT, s.wait())
                .await
                .expect("service stops");
        }
        self._dir
    }
}

/// The same service for tests that drive a blocking client (the browser) on the test thread:
/// a [`TestApp`] on a runtime of its own, with blocking requests. Stops on drop.
pub struct BlockingApp {
    /// `http://127.0.0.1:PORT`.
    pub base: String,
    app: Option<TestApp>,
    rt: tokio::runtime::Runtime,
}

impl BlockingApp {
    /// Starts a service with the default settings.
    pub fn start() -> Self {
        Self::start_with(|_| {})
    }

    /// Starts a service with adjusted settings.
    pub fn start_with(adjust: impl FnOnce(&mut ServeArgs)) -> Self {
        let rt = tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .enable_all()
            .build()
            .expect("runtime");
        let app = rt.block_on(TestApp::spawn_with(adjust));
        Self {
            base: app.base.clone(),
            app: Some(app),
            rt,
        }
    }

    fn app(&self) -> &TestApp {
        self.app.as_ref().expect("running")
    }

    /// GET: status, content type and the body as text.
    pub fn get(&self, path: &str) -> (u16, String, String) {
        self.rt.block_on(async {
            let r = self
                .app()
                .client
                .get(self.app().url(path))
                .send()
                .await
                .expect("GET");
            let status = r.status().as_u16();
            let ct = r
                .headers()
                .get("content-type")
                .and_then(|v| v.to_str().ok())
                .unwrap_or("")
                .to_string();
            (status, ct, r.text().await.expect("body"))
        })
    }

    /// GET with extra request headers: status, the response headers and the body as text.
    pub fn get_with(
        &self,
        path: &str,
        headers: &[(&str, &str)],
    ) -> (u16, reqwest::header::HeaderMap, String) {
        self.rt.block_on(async {
            let mut req = self.app().client.get(self.app().url(path));
            for (k, v) in headers {
                req = req.header(*k, *v);
            }
            let r = req.send().await.expect("GET");
            let status = r.status().as_u16();
            let headers = r.headers().clone();
            (status, headers, r.text().await.expect("body"))
        })
    }

    /// Any request with extra headers and an optional JSON body: status, the response
    /// headers and the body as text.
    pub fn send(
        &self,
        method: reqwest::Method,
        path: &str,
        headers: &[(&str, &str)],
        body: Option<&Value>,
    ) -> (u16, reqwest::header::HeaderMap, String) {
        self.rt.block_on(async {
            let mut req = self.app().client.request(method, self.app().url(path));
            for (k, v) in headers {
                req = req.header(*k, *v);
            }
            if let Some(b) = body {
                req = req.json(b);
            }
            let r = req.send().await.expect("request");
            let status = r.status().as_u16();
            let headers = r.headers().clone();
            (status, headers, r.text().await.expect("body"))
        })
    }

    /// Submits a job (201 expected); its id.
    pub fn submit(&self, body: &Value) -> String {
        self.rt.block_on(self.app().submit_ok(body))
    }

    /// POST without a body; the status code.
    pub fn post(&self, path: &str) -> u16 {
        self.rt.block_on(async {
            let r = self
                .app()
                .client
                .post(self.app().url(path))
                .send()
                .await
                .expect("POST");
            r.status().as_u16()
        })
    }

    /// Waits until the job succeeded (failing on failed or cancelled); the final job.
    pub fn wait_finished(&self, id: &str) -> Value {
        let seen = self.rt.block_on(self.app().wait_job(id, |j| {
            assert!(
                !matches!(j["status"].as_str(), Some("failed" | "cancelled")),
                "{j}"
            );
            j["status"] == "succeeded"
        }));
        seen.last().cloned().unwrap_or(Value::Null)
    }
}

impl Drop for BlockingApp {
    fn drop(&mut self) {
        if let Some(app) = self.app.take() {
            self.rt.block_on(app.stop());
        }
    }
}

/// Status, content type and JSON body (Null if not JSON) of a response.
pub async fn split(r: reqwest::Response) -> (u16, String, Value) {
    let status = r.status().as_u16();
    let ct = r
        .headers()
        .get("content-type")
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    let bytes = r.bytes().await.expect("body");
    let v = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
    (status, ct, v)
}

/// A pool on a database file (for inspecting what was stored).
pub async fn open_pool(path: &Path) -> SqlitePool {
    let opts = SqliteConnectOptions::new()
        .filename(path)
        .busy_timeout(Duration::from_secs(10));
    SqlitePoolOptions::new()
        .max_connections(1)
        .connect_with(opts)
        .await
        .expect("open db")
}

/// What an uninterrupted run produces: every iteration's result and window profile bytes.
pub struct Reference {
    /// Results 1..=N.
    pub results: Vec<IterationResult>,
    /// Whole-rail profile bytes after each iteration.
    pub profiles: Vec<Vec<u8>>,
}

/// Runs the engine directly (independent of the service) on the spec.
pub fn reference_run(spec: &Value) -> Reference {
    reference_run_on(spec, &ContextCache::new(1))
}

/// [`reference_run`] taking the track context from `contexts` (specs on one track build it
/// once).
pub fn reference_run_on(spec: &Value, contexts: &ContextCache) -> Reference {
    let scenario = parse_spec(&spec.to_string())
        .expect("spec")
        .validate()
        .expect("valid");
    // The service runs the *normalised* spec; it must be the same scenario.
    let normalised = serde_json::to_string(&scenario.spec).expect("json");
    let again = parse_spec(&normalised)
        .expect("spec")
        .validate()
        .expect("valid");
    assert_eq!(
        again.spec, scenario.spec,
        "the normalised spec round-trips exactly"
    );
    let n = scenario.spec.iterations;
    let (ctx, _) = contexts
        .get_or_build(&again.track, &again.spec.modal)
        .expect("track context");
    let engine = Engine::with_context(again, ctx).expect("engine");
    let mut state = engine.initial_state();
    let mut results = Vec::new();
    let mut profiles = Vec::new();
    for _ in 0..n {
        let (r, next) = engine.step(&state, 1).expect("step");
        results.push(r);
        profiles.push(next.profile_bytes());
        state = next;
    }
    Reference { results, profiles }
}

/// (iteration, result JSON, roughness, growth, force BLOBs, window x0, dx, window profile).
pub type StoredRow = (i64, String, Vec<u8>, Vec<u8>, Vec<u8>, f64, f64, Vec<u8>);

/// The columns of a [`StoredRow`].
pub const STORED_COLUMNS: &str = "iteration, result_json, roughness_db, growth_per_pass, \
     force_db, window_x0_m, dx_m, window_profile";

/// Checks the stored iterations of `job_id` in the file against the reference, bit for bit;
/// no duplicate or missing iteration; `PRAGMA integrity_check` is ok.
pub async fn assert_stored_matches(db: &Path, job_id: &str, reference: &Reference) {
    let pool = open_pool(db).await;
    let integrity: String = sqlx::query_scalar("PRAGMA integrity_check")
        .fetch_one(&pool)
        .await
        .expect("pragma");
    assert_eq!(integrity, "ok");
    let rows: Vec<StoredRow> = sqlx::query_as(sqlx::AssertSqlSafe(format!(
        "SELECT {STORED_COLUMNS} FROM iterations WHERE job_id = ? ORDER BY iteration"
    )))
    .bind(job_id)
    .fetch_all(&pool)
    .await
    .expect("rows");
    pool.close().await;
    assert_rows_match(&rows, reference);
}

/// Checks stored iteration rows against the reference, bit for bit: iterations 1..N, none
/// missing or duplicated; results, spectra and window profiles identical.
pub fn assert_rows_match(rows: &[StoredRow], reference: &Reference) {
    let numbers: Vec<i64> = rows.iter().map(|r| r.0).collect();
    let expected: Vec<i64> = (1..=reference.results.len() as i64).collect();
    assert_eq!(
        numbers, expected,
        "iterations 1..N, none missing or duplicated"
    );
    let le = |v: &[f64]| -> Vec<u8> { v.iter().flat_map(|x| x.to_le_bytes()).collect() };
    for (row, (want, profile)) in rows
        .iter()
        .zip(reference.results.iter().zip(&reference.profiles))
    {
        let (n, json, rough, growth, force, x0, dx, window) = row;
        assert_eq!(
            json,
            &serde_json::to_string(want).expect("json"),
            "iteration {n} result"
        );
        assert_eq!(
            rough,
            &le(&want.roughness_level_db),
            "iteration {n} roughness bits"
        );
        assert_eq!(
            growth,
            &le(&want.growth_rate_per_pass),
            "iteration {n} growth bits"
        );
        let mut f = Vec::new();
        for t in &want.trains {
            f.extend_from_slice(&t.force_level_db.leading);
            f.extend_from_slice(&t.force_level_db.trailing);
        }
        assert_eq!(force, &le(&f), "iteration {n} force bits");
        let w0 = (x0 / dx).round() as usize * 8;
        assert_eq!(
            &profile[w0..w0 + window.len()],
            window.as_slice(),
            "iteration {n} profile bits"
        );
    }
}

/// The real `railwear serve` process on a database file.
pub struct Binary {
    /// The child process.
    pub child: Child,
    /// `http://127.0.0.1:PORT`.
    pub base: String,
}

/// The address in a `railwear: listening on http://ADDR` start-up line, as text or as the
/// `fields.message` of a JSON log line (`--log-format json`).
fn listening_address(line: &str) -> Option<String> {
    const PREFIX: &str = "railwear: listening on ";
    if let Some(rest) = line.strip_prefix(PREFIX) {
        return Some(rest.trim().to_string());
    }
    let v: Value = serde_json::from_str(line).ok()?;
    let msg = v["fields"]["message"].as_str()?;
    msg.strip_prefix(PREFIX).map(|r| r.trim().to_string())
}

impl Binary {
    /// Starts the binary on `db` (port 0) with `extra` flags and waits for its address.
    pub fn start(db: impl AsRef<OsStr>, log: &Path, extra: &[&str]) -> Self {
        Self::start_logging(db, log, "warn", extra)
    }

    /// [`Binary::start`] with the log filter `log_filter` (`--log`).
    pub fn start_logging(
        db: impl AsRef<OsStr>,
        log: &Path,
        log_filter: &str,
        extra: &[&str],
    ) -> Self {
        let mut args: Vec<&OsStr> = vec!["serve".as_ref(), "--db".as_ref(), db.as_ref()];
        args.extend(
            [
                "--bind",
                "127.0.0.1:0",
                "--lease-secs",
                "2",
                "--poll-ms",
                "100",
            ]
            .map(OsStr::new),
        );
        args.extend(["--log", log_filter].map(OsStr::new));
        args.extend(extra.iter().map(OsStr::new));
        let (child, base) =
            spawn_ready(&args, log, |text| text.lines().find_map(listening_address));
        Self { child, base }
    }

    /// SIGKILL and reap.
    pub fn kill(mut self) {
        self.child.kill().expect("kill");
        self.child.wait().expect("wait");
    }

    /// SIGTERM (through `kill -TERM`).
    pub fn terminate(&self) {
        sigterm(&self.child);
    }

    /// Waits for the process to exit (bounded); returns its status and how long it took.
    pub fn wait_exit(&mut self, bound: Duration) -> (std::process::ExitStatus, Duration) {
        wait_exit(&mut self.child, bound)
    }
}

/// Spawns `railwear ARGS` with its stderr in `log` and waits (bounded by [`WAIT`]) until
/// `ready` finds what it needs in the log; a process that exits first fails the test.
// The child is handed to the caller, whose `kill` / `wait_exit` reap it.
#[allow(clippy::zombie_processes)]
fn spawn_ready<T>(args: &[&OsStr], log: &Path, ready: impl Fn(&str) -> Option<T>) -> (Child, T) {
    let log_file = std::fs::File::create(log).expect("log file");
    let mut child = Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::from(log_file))
        .spawn()
        .expect("spawn railwear");
    let start = Instant::now();
    loop {
        let text = std::fs::read_to_string(log).unwrap_or_default();
        if let Some(found) = ready(&text) {
            return (child, found);
        }
        if start.elapsed() > WAIT || child.try_wait().ok().flatten().is_some() {
            let _ = child.kill();
            let _ = child.wait();
            panic!("railwear {args:?} did not start: {text}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// SIGTERM (through `kill -TERM`).
fn sigterm(child: &Child) {
    let status = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .expect("kill -TERM");
    assert!(status.success());
}

/// Waits for `child` to exit (bounded; killed and failing after `bound`); its status and how
/// long it took.
fn wait_exit(child: &mut Child, bound: Duration) -> (std::process::ExitStatus, Duration) {
    let start = Instant::now();
    loop {
        if let Some(s) = child.try_wait().expect("try_wait") {
            return (s, start.elapsed());
        }
        if start.elapsed() > bound {
            let _ = child.kill();
            let _ = child.wait();
            panic!("railwear did not exit within {bound:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// A blocking-free client for a [`Binary`].
pub struct Remote {
    /// Base URL.
    pub base: String,
    /// Client.
    pub client: reqwest::Client,
}

impl Remote {
    /// A client of `bin`.
    pub fn of(bin: &Binary) -> Self {
        Self {
            base: bin.base.clone(),
            client: reqwest::Client::new(),
        }
    }

    /// GET JSON.
    pub async fn get(&self, path: &str) -> (u16, Value) {
        let r = self
            .client
            .get(format!("{}{path}", self.base))
            .send()
            .await
            .expect("GET");
        let (s, _, v) = split(r).await;
        (s, v)
    }

    /// GET JSON, asked again while the answer is the documented 503 "busy" (a study's
    /// results before its track facts are computed: the service says to retry), bounded.
    pub async fn get_when_ready(&self, path: &str) -> (u16, Value) {
        let start = Instant::now();
        loop {
            let (s, v) = self.get(path).await;
            if s != 503 || v["type"] != "urn:railwear:problem:busy" {
                return (s, v);
            }
            assert!(start.elapsed() < WAIT, "{path} still busy: {v}");
            tokio::time::sleep(Duration::from_millis(200)).await;
        }
    }

    /// Submits a job, returns its id.
    pub async fn submit(&self, body: &Value) -> String {
        let r = self
            .client
            .post(format!("{}/v1/jobs", self.base))
            .json(body)
            .send()
            .await
            .expect("POST");
        let (s, _, v) = split(r).await;
        assert_eq!(s, 201, "{v}");
        v["id"].as_str().expect("id").to_string()
    }

    /// Polls the job until `pred` (bounded).
    pub async fn wait_job(&self, id: &str, pred: impl Fn(&Value) -> bool) -> Value {
        let start = Instant::now();
        loop {
            let (s, job) = self.get(&format!("/v1/jobs/{id}")).await;
            assert_eq!(s, 200, "{job}");
            if pred(&job) {
                return job;
            }
            assert!(start.elapsed() < WAIT, "timed out on job {id}: {job}");
            tokio::time::sleep(Duration::from_millis(30)).await;
        }
    }
}

/// `job.progress.iteration`.
pub fn done(job: &Value) -> i64 {
    job["progress"]["iteration"].as_i64().unwrap_or(-1)
}

/// `job.status`.
pub fn status(job: &Value) -> &str {
    job["status"].as_str().unwrap_or("")
}

/// A real `railwear worker` process.
pub struct WorkerProcess {
    /// The child process.
    pub child: Child,
    /// Its stderr log file.
    pub log: PathBuf,
}

impl WorkerProcess {
    /// Starts `railwear worker --db DB` (lease 2 s, poll 100 ms, `--log info`) with `extra`
    /// flags and waits for its start-up line.
    pub fn start(db: &str, log: &Path, extra: &[&str]) -> Self {
        let mut args: Vec<&OsStr> = [
            "worker",
            "--db",
            db,
            "--lease-secs",
            "2",
            "--poll-ms",
            "100",
        ]
        .map(OsStr::new)
        .to_vec();
        args.extend(["--log", "info"].map(OsStr::new));
        args.extend(extra.iter().map(OsStr::new));
        let (child, ()) = spawn_ready(&args, log, |text| {
            text.contains("railwear: worker running").then_some(())
        });
        Self {
            child,
            log: log.to_path_buf(),
        }
    }

    /// SIGTERM, then waits (bounded) for the exit; its status.
    pub fn terminate_and_wait(mut self, bound: Duration) -> std::process::ExitStatus {
        sigterm(&self.child);
        wait_exit(&mut self.child, bound).0
    }

    /// What it logged so far.
    pub fn log_text(&self) -> String {
        std::fs::read_to_string(&self.log).unwrap_or_default()
    }

    /// SIGKILL and reap.
    pub fn kill(mut self) {
        self.child.kill().expect("kill");
        self.child.wait().expect("wait");
    }
}
