//! The container files, checked without a Docker engine: the Dockerfile builds with the
//! README's build command on the pinned toolchain, runs as a non-root user with the database
//! on the `/data` volume, probes a path the router really serves, and every `RAILWEAR_*`
//! variable of the Dockerfile and of the compose file's API service is a real flag of
//! `railwear serve` (of its worker service: of `railwear worker`).

use std::path::Path;
use std::process::Command;

use crate::helpers::TestApp;

fn read(path: &str) -> String {
    let full = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{}: {e}", full.display()))
}

/// Dockerfile instructions (continuation lines joined, comments dropped): (KEYWORD, args).
fn instructions(dockerfile: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut pending = String::new();
    for line in dockerfile.lines() {
        let t = line.trim();
        if pending.is_empty() && (t.is_empty() || t.starts_with('#')) {
            continue;
        }
        if let Some(head) = t.strip_suffix('\\') {
            pending.push_str(head.trim_end());
            pending.push(' ');
            continue;
        }
        pending.push_str(t);
        let full = std::mem::take(&mut pending);
        let (kw, rest) = full.split_once(char::is_whitespace).unwrap_or((&full, ""));
        out.push((kw.to_ascii_uppercase(), rest.trim().to_string()));
    }
    assert!(pending.is_empty(), "dangling continuation line");
    out
}

/// The stages: (FROM image, instructions of the stage).
fn stages(dockerfile: &str) -> Vec<(String, Vec<(String, String)>)> {
    let mut out: Vec<(String, Vec<(String, String)>)> = Vec::new();
    for (kw, args) in instructions(dockerfile) {
        if kw == "FROM" {
            let image = args.split_whitespace().next().unwrap_or("").to_string();
            out.push((image, Vec::new()));
        } else if let Some(stage) = out.last_mut() {
            stage.1.push((kw, args));
        } else {
            panic!("{kw} before the first FROM");
        }
    }
    out
}

/// The README's build command: the `cargo build …` line of a shell block (comment dropped).
fn readme_build_command() -> String {
    let readme = read("README.md");
    let mut in_block = false;
    let mut found = Vec::new();
    for line in readme.lines() {
        if line.trim_start().starts_with("```") {
            in_block = !in_block;
            continue;
        }
        let cmd = line.split('#').next().unwrap_or("").trim();
        if in_block && cmd.starts_with("cargo build") {
            found.push(cmd.split_whitespace().collect::<Vec<_>>().join(" "));
        }
    }
    assert!(!found.is_empty(), "the README shows no cargo build command");
    found.dedup();
    assert_eq!(found.len(), 1, "one build command in the README: {found:?}");
    found.remove(0)
}

#[test]
fn the_image_builds_with_the_readme_command_and_runs_unprivileged() {
    let dockerfile = read("docker/Dockerfile");
    let stages = stages(&dockerfile);
    assert_eq!(stages.len(), 2, "a build and a runtime stage");
    let (build_image, build) = &stages[0];
    let (runtime_image, runtime) = &stages[1];
    assert_eq!(build_image, "rust:1.95-bookworm");
    assert_eq!(runtime_image, "debian:bookworm-slim");

    let command = readme_build_command();
    assert_eq!(command, "cargo build --release --locked");
    let runs: Vec<String> = build
        .iter()
        .filter(|(k, _)| k == "RUN")
        .map(|(_, a)| a.split_whitespace().collect::<Vec<_>>().join(" "))
        .collect();
    let cargo: Vec<&String> = runs.iter().filter(|r| r.contains("cargo build")).collect();
    assert_eq!(cargo.len(), 1, "{runs:?}");
    assert_eq!(
        cargo[0], &command,
        "the Dockerfile builds exactly as the README says"
    );
    assert!(
        !runtime.iter().any(|(_, a)| a.contains("cargo ")),
        "nothing is built at run time"
    );
    assert!(
        runtime.iter().any(|(k, a)| k == "COPY"
            && a.starts_with("--from=build ")
            && a.contains("/target/release/railwear")),
        "the runtime stage takes the release binary"
    );

    // The last USER of the runtime stage is not root, and is created with a non-zero id.
    let user = runtime
        .iter()
        .rev()
        .find(|(k, _)| k == "USER")
        .map(|(_, a)| a.clone())
        .expect("a USER in the runtime stage");
    let name = user.split(':').next().unwrap_or("");
    assert!(!matches!(name, "" | "root" | "0"), "runs as {user}");
    let created = runtime
        .iter()
        .find(|(k, a)| k == "RUN" && a.contains("useradd") && a.contains(name))
        .map(|(_, a)| a.clone())
        .expect("the user is created");
    let uid = created
        .split_whitespace()
        .skip_while(|w| *w != "--uid")
        .nth(1)
        .and_then(|u| u.parse::<u32>().ok())
        .expect("useradd --uid N");
    assert!(uid > 0, "uid {uid}");

    // The database lives on the /data volume, the service listens on the exposed port.
    let env: Vec<&String> = runtime
        .iter()
        .filter(|(k, _)| k == "ENV")
        .map(|(_, a)| a)
        .collect();
    let env_text = env.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(" ");
    assert!(
        env_text.contains("RAILWEAR_DB=sqlite:///data/railwear.db"),
        "{env_text}"
    );
    assert!(
        env_text.contains("RAILWEAR_BIND=0.0.0.0:8080"),
        "{env_text}"
    );
    assert!(
        runtime
            .iter()
            .any(|(k, a)| k == "VOLUME" && a.contains("/data")),
        "a /data volume"
    );
    assert!(
        runtime.iter().any(|(k, a)| k == "EXPOSE" && a == "8080"),
        "EXPOSE 8080"
    );
    let healthcheck = runtime
        .iter()
        .find(|(k, _)| k == "HEALTHCHECK")
        .map(|(_, a)| a.clone())
        .expect("a HEALTHCHECK");
    assert!(healthcheck.contains(" CMD "), "{healthcheck}");
    assert!(
        runtime
            .iter()
            .any(|(k, a)| k == "RUN" && a.contains("apt-get install") && a.contains("curl")),
        "the probe's curl is installed"
    );
    assert_eq!(healthcheck_path(&healthcheck), "/healthz");

    let ignore = read(".dockerignore");
    for entry in ["target/", ".git/", "*.db"] {
        assert!(
            ignore.lines().any(|l| l.trim() == entry),
            ".dockerignore lacks {entry}"
        );
    }
}

/// The path probed by a HEALTHCHECK command (`http://HOST:PORT/PATH`).
fn healthcheck_path(cmd: &str) -> String {
    let at = cmd.find("http://").expect("an http:// URL");
    let url = &cmd[at + "http://".len()..];
    let path_at = url.find('/').expect("a path");
    url[path_at..]
        .split(|c: char| c == '"' || c == '\'' || c.is_whitespace())
        .next()
        .unwrap_or("")
        .to_string()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_healthcheck_path_is_served_by_the_router() {
    let path = healthcheck_path(
        &instructions(&read("docker/Dockerfile"))
            .into_iter()
            .find(|(k, _)| k == "HEALTHCHECK")
            .map(|(_, a)| a)
            .expect("a HEALTHCHECK"),
    );
    // The probe carries no token: it must answer even with authentication on for reads.
    let app = TestApp::spawn_with(|cfg| {
        cfg.api.api_token = Some(railwear::service::config::ApiToken::new(
            "docker-test-token",
        ));
        cfg.api.protect_reads = true;
    })
    .await;
    let (status, _, _) = app.get(&path).await;
    assert_eq!(status, 200, "{path}");
    app.stop().await;
}

/// The `environment` list of a compose service: `NAME=value`, or a bare `NAME` passed through
/// from the shell.
fn compose_env(svc: &serde_json::Value) -> Vec<&str> {
    svc["environment"]
        .as_array()
        .expect("environment list")
        .iter()
        .filter_map(|v| v.as_str())
        .collect()
}

/// The value of `NAME=value` in a compose environment list.
fn compose_var<'a>(env: &[&'a str], name: &str) -> Option<&'a str> {
    env.iter()
        .copied()
        .find_map(|e| e.strip_prefix(name)?.strip_prefix('='))
}

/// The `[env: …]` names of `railwear SUBCOMMAND --help`, from the real binary.
fn help_of(subcommand: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args([subcommand, "--help"])
        .output()
        .expect("help");
    assert!(out.status.success(), "railwear {subcommand} --help failed");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Seconds of a compose duration written as `Ns` (`stop_grace_period: 30s`).
fn compose_secs(value: &serde_json::Value) -> u64 {
    value
        .as_str()
        .and_then(|s| s.strip_suffix('s'))
        .and_then(|n| n.parse::<u64>().ok())
        .unwrap_or_else(|| panic!("a duration in seconds like 30s: {value}"))
}

#[test]
fn compose_scales_out_on_postgres_with_an_api_node_and_workers_on_real_settings() {
    let text = read("docker/compose.yaml");
    let compose: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text).expect("compose parses");
    let compose = serde_json::to_value(compose).expect("as JSON");
    assert_eq!(compose["name"], "railwear");
    let services = compose["services"].as_object().expect("services");
    let mut names: Vec<&str> = services.keys().map(|k| k.as_str()).collect();
    names.sort_unstable();
    assert_eq!(names, ["api", "postgres", "worker"]);
    let (postgres, api, worker) = (&services["postgres"], &services["api"], &services["worker"]);

    // PostgreSQL: its data on a declared named volume, a readiness probe the others wait on.
    assert_eq!(postgres["image"], "postgres:15");
    let pg_env = compose_env(postgres);
    let pg_user = compose_var(&pg_env, "POSTGRES_USER").expect("POSTGRES_USER");
    let pg_password = compose_var(&pg_env, "POSTGRES_PASSWORD").expect("POSTGRES_PASSWORD");
    let pg_db = compose_var(&pg_env, "POSTGRES_DB").expect("POSTGRES_DB");
    let pg_volumes: Vec<&str> = postgres["volumes"]
        .as_array()
        .expect("postgres volumes")
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    let data = pg_volumes
        .iter()
        .find(|v| v.ends_with(":/var/lib/postgresql/data"))
        .expect("a volume on the PostgreSQL data directory");
    let volume_name = data.trim_end_matches(":/var/lib/postgresql/data");
    assert!(
        compose["volumes"].get(volume_name).is_some(),
        "{volume_name} is a named volume"
    );
    let pg_probe = postgres["healthcheck"]["test"].to_string();
    assert!(pg_probe.contains("pg_isready"), "{pg_probe}");

    // The API node and the workers: the same image, started once PostgreSQL is ready, stopped
    // with more time than their grace period, on one lease length.
    for (name, svc) in [("api", api), ("worker", worker)] {
        assert_eq!(svc["build"]["context"], "..", "{name}");
        assert_eq!(svc["build"]["dockerfile"], "docker/Dockerfile", "{name}");
        assert_eq!(
            svc["depends_on"]["postgres"]["condition"], "service_healthy",
            "{name}"
        );
        let env = compose_env(svc);
        // The store is the postgres service, with its user, password and database.
        let url = compose_var(&env, "RAILWEAR_DB").expect("RAILWEAR_DB");
        let rest = url
            .strip_prefix("postgres://")
            .unwrap_or_else(|| panic!("{name}: a PostgreSQL RAILWEAR_DB: {url}"));
        let (userinfo, location) = rest.rsplit_once('@').expect("USER:PASSWORD@HOST");
        let (user, password) = userinfo.split_once(':').expect("USER:PASSWORD");
        let (host_port, db) = location.split_once('/').expect("HOST:PORT/DB");
        let host = host_port.split(':').next().unwrap_or("");
        assert_eq!(host, "postgres", "{name}: {url}");
        assert_eq!(
            (user, password, db),
            (pg_user, pg_password, pg_db),
            "{name}: {url}"
        );
        let grace = compose_var(&env, "RAILWEAR_GRACE_SECS")
            .and_then(|g| g.parse::<u64>().ok())
            .unwrap_or(10);
        assert!(
            compose_secs(&svc["stop_grace_period"]) > grace,
            "{name}: stop_grace_period longer than RAILWEAR_GRACE_SECS={grace}"
        );
        assert_eq!(
            compose_var(&env, "RAILWEAR_LEASE_SECS"),
            compose_var(&compose_env(api), "RAILWEAR_LEASE_SECS"),
            "{name}: one lease length on every process"
        );
    }

    // The API node: serves on the published port and computes nothing.
    assert!(
        api["command"].is_null() || api["command"] == serde_json::json!(["serve"]),
        "{}",
        api["command"]
    );
    let ports: Vec<&str> = api["ports"]
        .as_array()
        .expect("api ports")
        .iter()
        .filter_map(|p| p.as_str())
        .collect();
    assert!(ports.iter().any(|p| p.ends_with(":8080")), "{ports:?}");
    let api_env = compose_env(api);
    assert_eq!(compose_var(&api_env, "RAILWEAR_WORKERS"), Some("0"));
    assert_eq!(compose_var(&api_env, "RAILWEAR_BIND"), Some("0.0.0.0:8080"));
    // The token is optional: passed through without a value (unset stays unset; an empty
    // value would be refused at start-up).
    assert!(api_env.contains(&"RAILWEAR_API_TOKEN"), "{api_env:?}");
    assert!(api_env.contains(&"RAILWEAR_PROTECT_READS"), "{api_env:?}");

    // The workers: `railwear worker`, no published port and no fixed container name (so
    // `--scale worker=N` works), probed on their own health port instead of RAILWEAR_BIND.
    assert_eq!(worker["command"], serde_json::json!(["worker"]));
    assert!(worker.get("ports").is_none(), "{}", worker["ports"]);
    assert!(worker.get("container_name").is_none());
    let worker_env = compose_env(worker);
    let health_bind = compose_var(&worker_env, "RAILWEAR_HEALTH_BIND").expect("a health port");
    let health_port = health_bind.rsplit(':').next().unwrap_or("");
    let probe = worker["healthcheck"]["test"]
        .as_array()
        .expect("a worker healthcheck replacing the image's")
        .iter()
        .filter_map(|v| v.as_str())
        .collect::<Vec<_>>()
        .join(" ");
    assert!(probe.contains(&format!(":{health_port}/")), "{probe}");
    let path = healthcheck_path(&probe);
    assert!(matches!(path.as_str(), "/readyz" | "/healthz"), "{probe}");
    assert!(compose_var(&worker_env, "RAILWEAR_CONCURRENCY").is_some());

    // Every RAILWEAR_* variable is a real setting of the command it is given to: the API
    // node's and the Dockerfile's of `railwear serve`, the workers' of `railwear worker`.
    let serve_help = help_of("serve");
    let worker_help = help_of("worker");
    let dockerfile = read("docker/Dockerfile");
    let mut serve_names: Vec<String> = api_env
        .iter()
        .map(|e| e.split('=').next().unwrap_or("").to_string())
        .collect();
    serve_names.extend(
        dockerfile
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .filter(|w| w.starts_with("RAILWEAR_"))
            .map(str::to_string),
    );
    let worker_names: Vec<String> = worker_env
        .iter()
        .map(|e| e.split('=').next().unwrap_or("").to_string())
        .collect();
    for (command, help, names) in [
        ("serve", &serve_help, serve_names),
        ("worker", &worker_help, worker_names),
    ] {
        for name in names.iter().filter(|n| n.starts_with("RAILWEAR_")) {
            assert!(
                help.contains(&format!("[env: {name}")),
                "{name} is not a setting of railwear {command}"
            );
        }
    }
}
