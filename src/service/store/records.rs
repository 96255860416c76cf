//! Measured roughness records in the store: one table `roughness_records` on both backends
//! (`migrations/*/20261217100000_roughness.sql`), the same SQL text on both (sqlx binds
//! `$1, $2, …` on SQLite too); each statement is a single row operation, so no transaction is
//! needed. SQLite writes go through the one writer connection, reads through the read pool.

use sqlx::{ColumnIndex, Decode, Row, Type};

use super::{JobId, PgStore, SqliteStore, Store, StoreError, now_ms};

/// A record to insert.
#[derive(Clone, Debug)]
pub struct NewRoughness {
    /// Name (free text).
    pub name: String,
    /// Processing parameters JSON.
    pub params_json: String,
    /// The raw file.
    pub raw: Vec<u8>,
    /// The report JSON.
    pub report_json: String,
    /// Samples of the record.
    pub samples: i64,
    /// Sample step, m.
    pub dx_m: f64,
    /// Record length, m.
    pub length_m: f64,
    /// Largest exceedance of the ISO 3095 limit, dB.
    pub max_exceedance_db: Option<f64>,
}

/// One stored record (without its raw file).
#[derive(Clone, Debug)]
pub struct RoughnessRow {
    /// Insertion order (list cursor).
    pub seq: i64,
    /// Public id.
    pub id: JobId,
    /// Name.
    pub name: String,
    /// Processing parameters JSON.
    pub params_json: String,
    /// The report JSON.
    pub report_json: String,
    /// Samples.
    pub samples: i64,
    /// Step, m.
    pub dx_m: f64,
    /// Length, m.
    pub length_m: f64,
    /// Largest exceedance of the ISO 3095 limit, dB.
    pub max_exceedance_db: Option<f64>,
    /// Created, Unix ms.
    pub created_ms: i64,
}

const COLUMNS: &str = "seq, id, name, params_json, report_json, samples, dx_m, length_m, \
     max_exceedance_db, created_ms";

const INSERT: &str = "INSERT INTO roughness_records (id, name, params_json, raw, report_json, \
     samples, dx_m, length_m, max_exceedance_db, created_ms) \
     VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10) RETURNING seq, id, name, params_json, \
     report_json, samples, dx_m, length_m, max_exceedance_db, created_ms";

fn decode<'r, R>(r: &'r R) -> Result<RoughnessRow, sqlx::Error>
where
    R: Row,
    for<'a> &'a str: ColumnIndex<R>,
    String: Decode<'r, R::Database> + Type<R::Database>,
    i64: Decode<'r, R::Database> + Type<R::Database>,
    f64: Decode<'r, R::Database> + Type<R::Database>,
    Option<f64>: Decode<'r, R::Database> + Type<R::Database>,
{
    Ok(RoughnessRow {
        seq: r.try_get("seq")?,
        id: JobId::from_column(&r.try_get::<String, _>("id")?, "id")?,
        name: r.try_get("name")?,
        params_json: r.try_get("params_json")?,
        report_json: r.try_get("report_json")?,
        samples: r.try_get("samples")?,
        dx_m: r.try_get("dx_m")?,
        length_m: r.try_get("length_m")?,
        max_exceedance_db: r.try_get("max_exceedance_db")?,
        created_ms: r.try_get("created_ms")?,
    })
}

fn not_found(id: &JobId) -> StoreError {
    StoreError::NotFound(format!("roughness record {id}"))
}

/// The same method bodies on both backends (`$pool_w` for writes, `$pool_r` for reads).
macro_rules! record_methods {
    ($store:ty, $w:ident, $r:ident) => {
        impl $store {
            /// Inserts a record; the new row.
            pub async fn insert_roughness(
                &self,
                rec: NewRoughness,
            ) -> Result<RoughnessRow, StoreError> {
                let row = sqlx::query(INSERT)
                    .bind(JobId::new().to_string())
                    .bind(rec.name)
                    .bind(rec.params_json)
                    .bind(rec.raw)
                    .bind(rec.report_json)
                    .bind(rec.samples)
                    .bind(rec.dx_m)
                    .bind(rec.length_m)
                    .bind(rec.max_exceedance_db)
                    .bind(now_ms())
                    .fetch_one(&self.$w)
                    .await?;
                Ok(decode(&row)?)
            }

            /// One record ([`StoreError::NotFound`] if there is none).
            pub async fn roughness(&self, id: &JobId) -> Result<RoughnessRow, StoreError> {
                let sql = format!("SELECT {COLUMNS} FROM roughness_records WHERE id = $1");
                let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                    .bind(id.to_string())
                    .fetch_optional(&self.$r)
                    .await?;
                match row {
                    Some(r) => Ok(decode(&r)?),
                    None => Err(not_found(id)),
                }
            }

            /// The raw file of a record.
            pub async fn roughness_raw(&self, id: &JobId) -> Result<Vec<u8>, StoreError> {
                let raw: Option<Vec<u8>> =
                    sqlx::query_scalar("SELECT raw FROM roughness_records WHERE id = $1")
                        .bind(id.to_string())
                        .fetch_optional(&self.$r)
                        .await?;
                raw.ok_or_else(|| not_found(id))
            }

            /// Records newest first, strictly older than `before_seq`.
            pub async fn list_roughness(
                &self,
                before_seq: Option<i64>,
                limit: u32,
            ) -> Result<Vec<RoughnessRow>, StoreError> {
                let sql = format!(
                    "SELECT {COLUMNS} FROM roughness_records WHERE seq < $1 ORDER BY seq DESC LIMIT $2"
                );
                let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                    .bind(before_seq.unwrap_or(i64::MAX))
                    .bind(i64::from(limit))
                    .fetch_all(&self.$r)
                    .await?;
                Ok(found.iter().map(decode).collect::<Result<_, _>>()?)
            }

            /// Deletes a record ([`StoreError::NotFound`] if there is none). Jobs that
            /// started from it keep their copy of its data (in their spec).
            pub async fn delete_roughness(&self, id: &JobId) -> Result<(), StoreError> {
                let done = sqlx::query("DELETE FROM roughness_records WHERE id = $1")
                    .bind(id.to_string())
                    .execute(&self.$w)
                    .await?;
                if done.rows_affected() == 0 {
                    return Err(not_found(id));
                }
                Ok(())
            }
        }
    };
}

record_methods!(SqliteStore, writer, reader);
record_methods!(PgStore, pool, pool);

impl Store {
    /// Inserts a measured roughness record.
    pub async fn insert_roughness(&self, rec: NewRoughness) -> Result<RoughnessRow, StoreError> {
        match self {
            Store::Sqlite(s) => s.insert_roughness(rec).await,
            Store::Postgres(s) => s.insert_roughness(rec).await,
        }
    }

    /// One record ([`StoreError::NotFound`] if there is none).
    pub async fn roughness(&self, id: &JobId) -> Result<RoughnessRow, StoreError> {
        match self {
            Store::Sqlite(s) => s.roughness(id).await,
            Store::Postgres(s) => s.roughness(id).await,
        }
    }

    /// The raw file of a record.
    pub async fn roughness_raw(&self, id: &JobId) -> Result<Vec<u8>, StoreError> {
        match self {
            Store::Sqlite(s) => s.roughness_raw(id).await,
            Store::Postgres(s) => s.roughness_raw(id).await,
        }
    }

    /// Records newest first, strictly older than `before_seq`.
    pub async fn list_roughness(
        &self,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<RoughnessRow>, StoreError> {
        match self {
            Store::Sqlite(s) => s.list_roughness(before_seq, limit).await,
            Store::Postgres(s) => s.list_roughness(before_seq, limit).await,
        }
    }

    /// Deletes a record.
    pub async fn delete_roughness(&self, id: &JobId) -> Result<(), StoreError> {
        match self {
            Store::Sqlite(s) => s.delete_roughness(id).await,
            Store::Postgres(s) => s.delete_roughness(id).await,
        }
    }
}
