//! Measured roughness records in the store: one table `roughness_records` on both backends
//! (`migrations/*/20261217100000_roughness.sql`), written once for both dialects; each
//! statement is a single row operation, so no transaction is needed. Reads by id, pages and
//! deletes are those of every resource table ([`super::resource`]).

use sqlx::{ColumnIndex, Decode, Row, Type};

use super::resource::{Table, decoder};
use super::{RecordId, Store, StoreError, now_ms};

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
    pub id: RecordId,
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
        id: RecordId::from_column(&r.try_get::<String, _>("id")?, "id")?,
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

/// The records table.
const TABLE: Table<RoughnessRow, super::id::Record> = Table {
    name: "roughness_records",
    columns: COLUMNS,
    decode: decoder!(decode),
    kind: std::marker::PhantomData,
};

impl Store {
    /// Inserts a measured roughness record; the new row.
    pub async fn insert_roughness(&self, rec: NewRoughness) -> Result<RoughnessRow, StoreError> {
        let sql = format!(
            "INSERT INTO roughness_records (id, name, params_json, raw, report_json, samples, \
             dx_m, length_m, max_exceedance_db, created_ms) \
             VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10) RETURNING {COLUMNS}"
        );
        on_backend!(self, db => {
            let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(RecordId::new().to_string())
                .bind(rec.name)
                .bind(rec.params_json)
                .bind(rec.raw)
                .bind(rec.report_json)
                .bind(rec.samples)
                .bind(rec.dx_m)
                .bind(rec.length_m)
                .bind(rec.max_exceedance_db)
                .bind(now_ms())
                .fetch_one(db.writer())
                .await?;
            Ok(decode(&row)?)
        })
    }

    /// One record ([`StoreError::NotFound`] if there is none).
    pub async fn roughness(&self, id: &RecordId) -> Result<RoughnessRow, StoreError> {
        self.row_by_id(&TABLE, id).await
    }

    /// The raw file of a record.
    pub async fn roughness_raw(&self, id: &RecordId) -> Result<Vec<u8>, StoreError> {
        let raw: Option<Vec<u8>> = on_backend!(self, db => {
            sqlx::query_scalar("SELECT raw FROM roughness_records WHERE id = $1")
                .bind(id.to_string())
                .fetch_optional(db.reader())
                .await?
        });
        raw.ok_or_else(|| TABLE.not_found(id))
    }

    /// Records newest first, strictly older than `before_seq`.
    pub async fn list_roughness(
        &self,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<RoughnessRow>, StoreError> {
        self.rows_newest(&TABLE, before_seq, limit).await
    }

    /// Deletes a record ([`StoreError::NotFound`] if there is none). Jobs that started from
    /// it keep their copy of its data (in their spec).
    pub async fn delete_roughness(&self, id: &RecordId) -> Result<(), StoreError> {
        self.delete_row(&TABLE, id).await
    }
}
