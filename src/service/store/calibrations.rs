//! Calibrations of the wear coefficient in the store: one table `calibrations` on both
//! backends (`migrations/*/20261217200000_calibrations.sql`), written once for both
//! dialects (single-row statements, no transaction; reads by id, pages and deletes are those
//! of every resource table, [`super::resource`]).

use sqlx::{ColumnIndex, Decode, Row, Type};

use super::resource::{Table, decoder};
use super::{CalibrationId, Store, StoreError, now_ms};

/// A calibration to insert.
#[derive(Clone, Debug)]
pub struct NewCalibration {
    /// Name (free text).
    pub name: String,
    /// The normalised request JSON.
    pub request_json: String,
    /// The fit JSON.
    pub result_json: String,
    /// Fitted K, kg/(N m).
    pub coefficient: f64,
}

/// One stored calibration.
#[derive(Clone, Debug)]
pub struct CalibrationRow {
    /// Insertion order (list cursor).
    pub seq: i64,
    /// Public id.
    pub id: CalibrationId,
    /// Name.
    pub name: String,
    /// The normalised request JSON.
    pub request_json: String,
    /// The fit JSON.
    pub result_json: String,
    /// Fitted K, kg/(N m).
    pub coefficient: f64,
    /// Created, Unix ms.
    pub created_ms: i64,
}

const COLUMNS: &str = "seq, id, name, request_json, result_json, coefficient, created_ms";

fn decode<'r, R>(r: &'r R) -> Result<CalibrationRow, sqlx::Error>
where
    R: Row,
    for<'a> &'a str: ColumnIndex<R>,
    String: Decode<'r, R::Database> + Type<R::Database>,
    i64: Decode<'r, R::Database> + Type<R::Database>,
    f64: Decode<'r, R::Database> + Type<R::Database>,
{
    Ok(CalibrationRow {
        seq: r.try_get("seq")?,
        id: CalibrationId::from_column(&r.try_get::<String, _>("id")?, "id")?,
        name: r.try_get("name")?,
        request_json: r.try_get("request_json")?,
        result_json: r.try_get("result_json")?,
        coefficient: r.try_get("coefficient")?,
        created_ms: r.try_get("created_ms")?,
    })
}

/// The calibrations table.
const TABLE: Table<CalibrationRow, super::id::Calibration> = Table {
    name: "calibrations",
    columns: COLUMNS,
    decode: decoder!(decode),
    kind: std::marker::PhantomData,
};

impl Store {
    /// Inserts a calibration; the new row.
    pub async fn insert_calibration(
        &self,
        c: NewCalibration,
    ) -> Result<CalibrationRow, StoreError> {
        let sql = format!(
            "INSERT INTO calibrations (id, name, request_json, result_json, coefficient, \
             created_ms) VALUES ($1, $2, $3, $4, $5, $6) RETURNING {COLUMNS}"
        );
        on_backend!(self, db => {
            let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(CalibrationId::new().to_string())
                .bind(c.name)
                .bind(c.request_json)
                .bind(c.result_json)
                .bind(c.coefficient)
                .bind(now_ms())
                .fetch_one(db.writer())
                .await?;
            Ok(decode(&row)?)
        })
    }

    /// One calibration ([`StoreError::NotFound`] if there is none).
    pub async fn calibration(&self, id: &CalibrationId) -> Result<CalibrationRow, StoreError> {
        self.row_by_id(&TABLE, id).await
    }

    /// Calibrations newest first, strictly older than `before_seq`.
    pub async fn list_calibrations(
        &self,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<CalibrationRow>, StoreError> {
        self.rows_newest(&TABLE, before_seq, limit).await
    }

    /// Deletes a calibration ([`StoreError::NotFound`] if there is none).
    pub async fn delete_calibration(&self, id: &CalibrationId) -> Result<(), StoreError> {
        self.delete_row(&TABLE, id).await
    }
}
