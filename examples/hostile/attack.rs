//! The hostile-load scenario shared by `tests/hostile.rs` (which asserts on it) and
//! `examples/hostile_load.rs` (which prints it for any binary, e.g. an older one): the real
//! `railwear serve` process with its default settings, one job computing, and many anonymous
//! clients asking for expensive reads that miss every cache.
//!
//! Each attacking client keeps one request outstanding at a time and asks for a unique
//! expensive read: a 2000-point direct receptance with a fresh upper frequency, or the
//! continuous-beam decay rate at a fresh tuning. A refused request (429, 503) is retried
//! after [`AttackConfig::retry_after_refusal`], ignoring `Retry-After` (an impatient client,
//! not a flood of new connections: the scenario measures CPU admission, not the socket
//! layer). Every `leave_early_every`-th client gives up on its requests after
//! `leave_after`, so some computations lose their client mid-way.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant, SystemTime};

use serde_json::{Value, json};

/// The real `railwear serve` on a fresh SQLite file, killed when dropped.
pub struct Server {
    child: Child,
    /// `http://127.0.0.1:PORT`.
    pub base: String,
    _dir: tempfile::TempDir,
}

impl Server {
    /// Starts `binary serve --bind 127.0.0.1:0` with `extra` arguments (the defaults otherwise)
    /// and waits for its listening line.
    pub fn start(binary: &Path, extra: &[&str]) -> Result<Self, String> {
        let dir = tempfile::tempdir().map_err(|e| format!("temp dir: {e}"))?;
        let db = format!("sqlite://{}", dir.path().join("hostile.db").display());
        let mut child = Command::new(binary)
            .args([
                "serve",
                "--db",
                &db,
                "--bind",
                "127.0.0.1:0",
                "--log",
                "warn",
            ])
            .args(extra)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| format!("spawn {}: {e}", binary.display()))?;
        let stderr = child.stderr.take().ok_or("no stderr")?;
        let (tx, rx) = std::sync::mpsc::channel();
        // Reads stderr to the end (so the pipe never fills) and hands over the address.
        std::thread::spawn(move || {
            let mut tx = Some(tx);
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                if let Some(addr) = line.strip_prefix("railwear: listening on ")
                    && let Some(tx) = tx.take()
                {
                    let _ = tx.send(addr.trim().to_string());
                }
            }
        });
        let base = rx
            .recv_timeout(Duration::from_secs(60))
            .map_err(|_| "the server printed no listening line".to_string())?;
        Ok(Self {
            child,
            base,
            _dir: dir,
        })
    }

    /// The process id (to read its CPU time).
    pub fn pid(&self) -> u32 {
        self.child.id()
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// CPU time (user + system) of process `pid` so far, s, from `/proc` (Linux).
pub fn cpu_seconds(pid: u32) -> Option<f64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // Fields after the command name (which may contain spaces) start after the last ')'.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let utime: f64 = fields.get(11)?.parse().ok()?;
    let stime: f64 = fields.get(12)?.parse().ok()?;
    // SAFETY: sysconf takes a constant and touches no memory of ours.
    let ticks = unsafe { libc::sysconf(libc::_SC_CLK_TCK) } as f64;
    Some((utime + stime) / ticks)
}

/// The value of an unlabelled series (or the first series starting with `name`) in the
/// Prometheus text of `/metrics`.
pub async fn metric(client: &reqwest::Client, base: &str, name: &str) -> Option<f64> {
    let text = client
        .get(format!("{base}/metrics"))
        .send()
        .await
        .ok()?
        .text()
        .await
        .ok()?;
    text.lines().filter(|l| !l.starts_with('#')).find_map(|l| {
        let (series, value) = l.rsplit_once(' ')?;
        (series == name).then(|| value.parse().ok()).flatten()
    })
}

/// Wall time of a job from its start to its finish, s (the service's own timestamps).
pub async fn run_job(client: &reqwest::Client, base: &str, spec: &Value) -> Result<f64, String> {
    let r = client
        .post(format!("{base}/v1/jobs"))
        .json(spec)
        .send()
        .await
        .map_err(|e| format!("submit: {e}"))?;
    let job: Value = r.json().await.map_err(|e| format!("submit body: {e}"))?;
    let id = job["id"]
        .as_str()
        .ok_or(format!("no id: {job}"))?
        .to_string();
    let deadline = Instant::now() + Duration::from_secs(600);
    loop {
        let job: Value = client
            .get(format!("{base}/v1/jobs/{id}"))
            .send()
            .await
            .map_err(|e| format!("poll: {e}"))?
            .json()
            .await
            .map_err(|e| format!("poll body: {e}"))?;
        match job["status"].as_str() {
            Some("succeeded") => {
                let at = |f: &str| -> Result<SystemTime, String> {
                    humantime::parse_rfc3339(job[f].as_str().unwrap_or(""))
                        .map_err(|e| format!("{f}: {e}"))
                };
                let wall = at("finished_at")?
                    .duration_since(at("started_at")?)
                    .map_err(|e| e.to_string())?;
                return Ok(wall.as_secs_f64());
            }
            Some("failed" | "cancelled") => return Err(format!("job ended: {job}")),
            _ => {}
        }
        if Instant::now() > deadline {
            return Err(format!("job {id} did not finish"));
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
}

/// The attack's settings.
#[derive(Clone, Debug)]
pub struct AttackConfig {
    /// Concurrent clients.
    pub clients: usize,
    /// How long the attack lasts.
    pub duration: Duration,
    /// Wait after a refusal before the next request.
    pub retry_after_refusal: Duration,
    /// Every this many clients, one gives up on each request after `leave_after` (0: none).
    pub leave_early_every: usize,
    /// How long a leaving client waits for an answer.
    pub leave_after: Duration,
    /// How long the other clients wait for an answer (their own timeout).
    pub patience: Duration,
}

impl Default for AttackConfig {
    fn default() -> Self {
        Self {
            clients: 16,
            duration: Duration::from_secs(30),
            retry_after_refusal: Duration::from_millis(100),
            leave_early_every: 4,
            leave_after: Duration::from_millis(300),
            patience: Duration::from_secs(30),
        }
    }
}

/// What the attacking clients saw.
#[derive(Clone, Debug, Default)]
pub struct AttackReport {
    /// Answers by status code.
    pub by_status: BTreeMap<u16, usize>,
    /// Requests the client gave up on (its own timeout) or that failed at the socket.
    pub gave_up: usize,
    /// Latencies of the refusals (429, 503).
    pub refusal_latencies: Vec<Duration>,
    /// Refusals without a `Retry-After` header.
    pub refusals_without_retry_after: usize,
    /// Latencies of the computed answers (200).
    pub answer_latencies: Vec<Duration>,
}

impl AttackReport {
    fn merge(&mut self, other: AttackReport) {
        for (k, v) in other.by_status {
            *self.by_status.entry(k).or_default() += v;
        }
        self.gave_up += other.gave_up;
        self.refusal_latencies.extend(other.refusal_latencies);
        self.refusals_without_retry_after += other.refusals_without_retry_after;
        self.answer_latencies.extend(other.answer_latencies);
    }

    /// Requests answered with `status`.
    pub fn count(&self, status: u16) -> usize {
        self.by_status.get(&status).copied().unwrap_or(0)
    }
}

/// The `q`-quantile (0..=1) of `v`, s (0 for an empty list).
pub fn quantile(v: &[Duration], q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let mut s: Vec<f64> = v.iter().map(Duration::as_secs_f64).collect();
    s.sort_by(f64::total_cmp);
    let i = ((s.len() - 1) as f64 * q).round() as usize;
    s[i.min(s.len() - 1)]
}

/// A unique expensive read: request `n` of the whole attack.
fn expensive_path(n: u64) -> String {
    // Distinct values for every n: no two requests share a cache entry.
    let fresh = n as f64 * 0.001;
    if n.is_multiple_of(2) {
        format!(
            "/v1/receptance?pads=soft&damper=none&method=direct&from=50&to={}&points=2000",
            4000.0 + fresh
        )
    } else {
        format!(
            "/v1/decay?pads=soft&damper=continuous_beam&tuning_hz={}",
            600.0 + fresh
        )
    }
}

/// Runs the attack against `base` and reports what the clients saw.
pub async fn attack(base: &str, cfg: &AttackConfig) -> AttackReport {
    let counter = Arc::new(AtomicU64::new(0));
    let end = Instant::now() + cfg.duration;
    let mut tasks = Vec::new();
    for c in 0..cfg.clients {
        let leaves = cfg.leave_early_every > 0 && c % cfg.leave_early_every == 0;
        let timeout = if leaves {
            cfg.leave_after
        } else {
            cfg.patience
        };
        let client = reqwest::Client::builder()
            .timeout(timeout)
            .build()
            .expect("client");
        let base = base.to_string();
        let counter = counter.clone();
        let retry = cfg.retry_after_refusal;
        tasks.push(tokio::spawn(async move {
            let mut report = AttackReport::default();
            while Instant::now() < end {
                let n = counter.fetch_add(1, Ordering::Relaxed);
                let t0 = Instant::now();
                match client
                    .get(format!("{base}{}", expensive_path(n)))
                    .send()
                    .await
                {
                    Ok(r) => {
                        let status = r.status().as_u16();
                        let retry_after = r.headers().contains_key("retry-after");
                        let _ = r.bytes().await;
                        let took = t0.elapsed();
                        *report.by_status.entry(status).or_default() += 1;
                        if status == 429 || status == 503 {
                            report.refusal_latencies.push(took);
                            if !retry_after {
                                report.refusals_without_retry_after += 1;
                            }
                            tokio::time::sleep(retry).await;
                        } else if status == 200 {
                            report.answer_latencies.push(took);
                        }
                    }
                    Err(_) => report.gave_up += 1,
                }
            }
            report
        }));
    }
    let mut total = AttackReport::default();
    for t in tasks {
        if let Ok(r) = t.await {
            total.merge(r);
        }
    }
    total
}

/// Polls `GET /v1/jobs/{id}` every 50 ms until `stop` and returns the latencies.
pub async fn poll_latencies(
    client: &reqwest::Client,
    base: &str,
    id: &str,
    stop: Instant,
) -> Vec<Duration> {
    let mut out = Vec::new();
    while Instant::now() < stop {
        let t0 = Instant::now();
        if let Ok(r) = client.get(format!("{base}/v1/jobs/{id}")).send().await {
            let _ = r.bytes().await;
            out.push(t0.elapsed());
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    out
}

/// The job of the scenario: the default spec (mixed traffic, canonical soft track, no
/// damper) with `iterations` iterations and roughness seed `seed`.
pub fn job_spec(iterations: u32, seed: u64) -> Value {
    json!({
        "name": "hostile-load probe",
        "iterations": iterations,
        "initial_roughness": { "seed": seed }
    })
}

/// The worker's scheduler account of all job iterations so far, s: (on a CPU, waiting for
/// one), from `railwear_iteration_cpu_seconds_total` and `…_cpu_wait_seconds_total` (`None`
/// where the server's kernel keeps no scheduler statistics).
pub async fn cpu_account(client: &reqwest::Client, base: &str) -> Option<(f64, f64)> {
    let on_cpu = metric(client, base, "railwear_iteration_cpu_seconds_total").await?;
    let waiting = metric(client, base, "railwear_iteration_cpu_wait_seconds_total").await?;
    Some((on_cpu, waiting))
}
