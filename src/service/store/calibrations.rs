//! Calibrations of the wear coefficient in the store: one table `calibrations` on both
//! backends (`migrations/*/20261217200000_calibrations.sql`), the same SQL text on both
//! (single-row statements, no transaction).

use sqlx::{ColumnIndex, Decode, Row, Type};

use super::{JobId, PgStore, SqliteStore, Store, StoreError, now_ms};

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
    pub id: JobId,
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
        id: JobId::from_column(&r.try_get::<String, _>("id")?, "id")?,
        name: r.try_get("name")?,
        request_json: r.try_get("request_json")?,
        result_json: r.try_get("result_json")?,
        coefficient: r.try_get("coefficient")?,
        created_ms: r.try_get("created_ms")?,
    })
}

fn not_found(id: &JobId) -> StoreError {
    StoreError::NotFound(format!("calibration {id}"))
}

/// The same method bodies on both backends (`$w` the write pool, `$r` the read pool).
macro_rules! calibration_methods {
    ($store:ty, $w:ident, $r:ident) => {
        impl $store {
            async fn insert_calibration(
                &self,
                c: NewCalibration,
            ) -> Result<CalibrationRow, StoreError> {
                let sql = format!(
                    "INSERT INTO calibrations (id, name, request_json, result_json, \
                     coefficient, created_ms) VALUES ($1, $2, $3, $4, $5, $6) RETURNING {COLUMNS}"
                );
                let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                    .bind(JobId::new().to_string())
                    .bind(c.name)
                    .bind(c.request_json)
                    .bind(c.result_json)
                    .bind(c.coefficient)
                    .bind(now_ms())
                    .fetch_one(&self.$w)
                    .await?;
                Ok(decode(&row)?)
            }

            async fn calibration(&self, id: &JobId) -> Result<CalibrationRow, StoreError> {
                let sql = format!("SELECT {COLUMNS} FROM calibrations WHERE id = $1");
                let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                    .bind(id.to_string())
                    .fetch_optional(&self.$r)
                    .await?;
                row.map(|r| decode(&r))
                    .transpose()?
                    .ok_or_else(|| not_found(id))
            }

            async fn list_calibrations(
                &self,
                before_seq: Option<i64>,
                limit: u32,
            ) -> Result<Vec<CalibrationRow>, StoreError> {
                let sql = format!(
                    "SELECT {COLUMNS} FROM calibrations WHERE seq < $1 ORDER BY seq DESC LIMIT $2"
                );
                let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                    .bind(before_seq.unwrap_or(i64::MAX))
                    .bind(i64::from(limit))
                    .fetch_all(&self.$r)
                    .await?;
                Ok(found.iter().map(decode).collect::<Result<_, _>>()?)
            }

            async fn delete_calibration(&self, id: &JobId) -> Result<(), StoreError> {
                let done = sqlx::query("DELETE FROM calibrations WHERE id = $1")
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

calibration_methods!(SqliteStore, writer, reader);
calibration_methods!(PgStore, pool, pool);

impl Store {
    /// Inserts a calibration; the new row.
    pub async fn insert_calibration(
        &self,
        c: NewCalibration,
    ) -> Result<CalibrationRow, StoreError> {
        on_backend!(self, s => s.insert_calibration(c).await)
    }

    /// One calibration ([`StoreError::NotFound`] if there is none).
    pub async fn calibration(&self, id: &JobId) -> Result<CalibrationRow, StoreError> {
        on_backend!(self, s => s.calibration(id).await)
    }

    /// Calibrations newest first, strictly older than `before_seq`.
    pub async fn list_calibrations(
        &self,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<CalibrationRow>, StoreError> {
        on_backend!(self, s => s.list_calibrations(before_seq, limit).await)
    }

    /// Deletes a calibration (jobs that used it keep its K in their spec).
    pub async fn delete_calibration(&self, id: &JobId) -> Result<(), StoreError> {
        on_backend!(self, s => s.delete_calibration(id).await)
    }
}
