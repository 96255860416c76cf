//! The container files, checked without a Docker engine: the Dockerfile builds with the
//! README's build command on the pinned toolchain, runs as a non-root user with the database
//! on the `/data` volume, probes a path the router really serves, and every `RAILWEAR_*`
//! variable of the Dockerfile and the compose file is a real flag of `railwear serve`.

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
        cfg.api_token = Some(railwear::service::config::ApiToken::new(
            "docker-test-token",
        ));
        cfg.protect_reads = true;
    })
    .await;
    let (status, _, _) = app.get(&path).await;
    assert_eq!(status, 200, "{path}");
    app.stop().await;
}

#[test]
fn compose_runs_the_image_with_a_volume_a_port_and_real_settings() {
    let text = read("docker/compose.yaml");
    let compose: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text).expect("compose parses");
    let compose = serde_json::to_value(compose).expect("as JSON");
    let services = compose["services"].as_object().expect("services");
    assert_eq!(services.len(), 1);
    let (_, svc) = services.iter().next().expect("a service");
    assert_eq!(svc["build"]["context"], "..");
    assert_eq!(svc["build"]["dockerfile"], "docker/Dockerfile");
    let ports: Vec<&str> = svc["ports"]
        .as_array()
        .expect("ports")
        .iter()
        .filter_map(|p| p.as_str())
        .collect();
    assert!(ports.iter().any(|p| p.ends_with(":8080")), "{ports:?}");
    let volumes: Vec<&str> = svc["volumes"]
        .as_array()
        .expect("volumes")
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    let named = volumes
        .iter()
        .find(|v| v.ends_with(":/data"))
        .expect("a volume on /data");
    let volume_name = named.trim_end_matches(":/data");
    assert!(
        compose["volumes"].get(volume_name).is_some(),
        "{volume_name} is a named volume"
    );
    let env: Vec<&str> = svc["environment"]
        .as_array()
        .expect("environment list")
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    assert!(
        env.contains(&"RAILWEAR_DB=sqlite:///data/railwear.db"),
        "{env:?}"
    );
    assert!(env.contains(&"RAILWEAR_BIND=0.0.0.0:8080"), "{env:?}");
    // The token is optional: passed through without a value (unset stays unset; an empty
    // value would be refused at start-up).
    assert!(env.contains(&"RAILWEAR_API_TOKEN"), "{env:?}");

    // Every RAILWEAR_* variable of the compose file and the Dockerfile is a real setting.
    let help = Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(["serve", "--help"])
        .output()
        .expect("help");
    let help = String::from_utf8_lossy(&help.stdout);
    let dockerfile = read("docker/Dockerfile");
    let mut names: Vec<String> = env
        .iter()
        .map(|e| e.split('=').next().unwrap_or("").to_string())
        .collect();
    names.extend(
        dockerfile
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .filter(|w| w.starts_with("RAILWEAR_"))
            .map(str::to_string),
    );
    for name in names {
        assert!(
            help.contains(&format!("[env: {name}")),
            "{name} is not a setting of railwear serve"
        );
    }
}
