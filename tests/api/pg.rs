//! The PostgreSQL side of the harness: a fresh database per test on the server named by
//! `RAILWEAR_TEST_DATABASE_URL` (its role needs `CREATEDB`). Without the variable the
//! PostgreSQL tests are skipped with a line on stderr — unless `RAILWEAR_REQUIRE_POSTGRES=1`
//! (set by `.ci/run`), which turns a missing server into a failure, so CI never skips them
//! silently.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use sqlx::postgres::{PgPool, PgPoolOptions};
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::Notify;

/// The server URL, or `None` (skip) when it is not configured and not required.
pub fn server_url(test: &str) -> Option<String> {
    match std::env::var("RAILWEAR_TEST_DATABASE_URL") {
        Ok(u) if !u.is_empty() => Some(u),
        _ => {
            assert!(
                std::env::var("RAILWEAR_REQUIRE_POSTGRES").as_deref() != Ok("1"),
                "{test}: RAILWEAR_REQUIRE_POSTGRES=1 but RAILWEAR_TEST_DATABASE_URL is not set"
            );
            eprintln!("{test}: skipped (set RAILWEAR_TEST_DATABASE_URL to run it on PostgreSQL)");
            None
        }
    }
}

/// `url` with its database name replaced by `db`.
pub fn with_database(url: &str, db: &str) -> String {
    let (base, query) = match url.split_once('?') {
        Some((b, q)) => (b, Some(q)),
        None => (url, None),
    };
    let scheme_end = base.find("://").map_or(0, |i| i + 3);
    let prefix = match base[scheme_end..].find('/') {
        Some(i) => &base[..scheme_end + i],
        None => base,
    };
    match query {
        Some(q) => format!("{prefix}/{db}?{q}"),
        None => format!("{prefix}/{db}"),
    }
}

/// A new, empty database on the test server; its URL (`None`: skipped, see [`server_url`]).
pub async fn fresh_database(test: &str) -> Option<String> {
    let server = server_url(test)?;
    let name = format!("railwear_t_{}", uuid::Uuid::new_v4().simple());
    let admin = PgPoolOptions::new()
        .max_connections(1)
        .connect(&server)
        .await
        .expect("connect to RAILWEAR_TEST_DATABASE_URL");
    sqlx::query(sqlx::AssertSqlSafe(format!("CREATE DATABASE {name}")))
        .execute(&admin)
        .await
        .expect("CREATE DATABASE (the test role needs CREATEDB)");
    admin.close().await;
    Some(with_database(&server, &name))
}

/// A pool on a test database (for inspecting what was stored, or for faults).
pub async fn pool(url: &str) -> PgPool {
    PgPoolOptions::new()
        .max_connections(2)
        .connect(url)
        .await
        .expect("connect")
}

/// Terminates the backends of this database's change listeners (the connections whose last
/// statement was `LISTEN`); how many.
pub async fn terminate_listeners(pool: &PgPool) -> i64 {
    let n: Vec<bool> = sqlx::query_scalar(
        "SELECT pg_terminate_backend(pid) FROM pg_stat_activity \
         WHERE datname = current_database() AND query LIKE 'LISTEN%' \
         AND pid <> pg_backend_pid()",
    )
    .fetch_all(pool)
    .await
    .expect("terminate listeners");
    n.into_iter().filter(|ok| *ok).count() as i64
}

/// A TCP proxy in front of the PostgreSQL server, to cut the network between the service and
/// its database: while it is down, open connections are dropped and new ones are closed at
/// once (what a service sees when the database host goes away).
pub struct Proxy {
    /// `127.0.0.1:PORT` to connect to instead of the server.
    pub addr: std::net::SocketAddr,
    down: Arc<AtomicBool>,
    cut: Arc<Notify>,
}

impl Proxy {
    /// Starts a proxy to `target` (`host:port`).
    pub async fn start(target: String) -> Self {
        let listener = TcpListener::bind("127.0.0.1:0").await.expect("bind proxy");
        let addr = listener.local_addr().expect("addr");
        let down = Arc::new(AtomicBool::new(false));
        let cut = Arc::new(Notify::new());
        let (d, c) = (down.clone(), cut.clone());
        tokio::spawn(async move {
            while let Ok((mut client, _)) = listener.accept().await {
                if d.load(Ordering::SeqCst) {
                    drop(client);
                    continue;
                }
                let target = target.clone();
                let c = c.clone();
                tokio::spawn(async move {
                    let Ok(mut server) = TcpStream::connect(&target).await else {
                        return;
                    };
                    tokio::select! {
                        _ = tokio::io::copy_bidirectional(&mut client, &mut server) => {}
                        _ = c.notified() => {}
                    }
                });
            }
        });
        Self { addr, down, cut }
    }

    /// Cuts every connection and refuses new ones until [`Proxy::restore`].
    pub fn cut(&self) {
        self.down.store(true, Ordering::SeqCst);
        self.cut.notify_waiters();
    }

    /// Lets connections through again.
    pub fn restore(&self) {
        self.down.store(false, Ordering::SeqCst);
    }
}

/// `host:port` of a PostgreSQL URL (default port 5432).
pub fn host_port(url: &str) -> String {
    let after = url.split_once("://").map_or(url, |(_, r)| r);
    let hostpart = after.split('/').next().unwrap_or(after);
    let hostpart = hostpart.rsplit_once('@').map_or(hostpart, |(_, h)| h);
    if hostpart.contains(':') {
        hostpart.to_string()
    } else {
        format!("{hostpart}:5432")
    }
}

/// `url` pointing at `addr` instead of its host and port.
pub fn via(url: &str, addr: std::net::SocketAddr) -> String {
    let hp = host_port(url);
    let plain = hp.trim_end_matches(":5432");
    if url.contains(&hp) {
        url.replacen(&hp, &addr.to_string(), 1)
    } else {
        url.replacen(plain, &addr.to_string(), 1)
    }
}

#[test]
fn urls_are_rewritten_for_databases_and_proxies() {
    assert_eq!(
        with_database("postgres://u:p@h:5432/postgres", "x"),
        "postgres://u:p@h:5432/x"
    );
    assert_eq!(with_database("postgres://h", "x"), "postgres://h/x");
    assert_eq!(host_port("postgres://u:p@h:5433/db"), "h:5433");
    assert_eq!(host_port("postgres://h/db"), "h:5432");
    let a: std::net::SocketAddr = "127.0.0.1:9".parse().expect("addr");
    assert_eq!(
        via("postgres://u:p@h:5433/db", a),
        "postgres://u:p@127.0.0.1:9/db"
    );
    assert_eq!(via("postgres://u@h/db", a), "postgres://u@127.0.0.1:9/db");
}

/// The stored iteration rows of a job on PostgreSQL (for [`crate::helpers::assert_rows_match`]).
pub async fn stored_rows(pool: &PgPool, job: &str) -> Vec<crate::helpers::StoredRow> {
    sqlx::query_as(sqlx::AssertSqlSafe(format!(
        "SELECT {} FROM iterations WHERE job_id = $1 ORDER BY iteration",
        crate::helpers::STORED_COLUMNS
    )))
    .bind(job)
    .fetch_all(pool)
    .await
    .expect("rows")
}
