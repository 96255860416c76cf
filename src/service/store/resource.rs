//! What stored resources with a public id and an insertion order share (measured roughness
//! records, calibrations): the read of one by id, the newest-first page, and the delete —
//! written once for every such table and both dialects. Each table's insert stays with its
//! row type (its columns differ).

use sqlx::postgres::PgRow;
use sqlx::sqlite::SqliteRow;

use super::{Id, Store, StoreError};

/// A row decoder for both dialects (one generic decoder, named for each; see [`decoder!`]).
pub(super) struct Decoder<T> {
    /// On SQLite rows.
    pub sqlite: fn(&SqliteRow) -> Result<T, sqlx::Error>,
    /// On PostgreSQL rows.
    pub postgres: fn(&PgRow) -> Result<T, sqlx::Error>,
}

/// The [`Decoder`] of a decoder generic over the row type.
macro_rules! decoder {
    ($f:path) => {
        super::resource::Decoder {
            sqlite: |r| $f(r),
            postgres: |r| $f(r),
        }
    };
}
pub(super) use decoder;

/// A table of resources: `id` (the public id, text) and `seq` (insertion order) columns,
/// `columns` selected for a row, decoded by `decode`.
pub(super) struct Table<T, K> {
    /// Table name.
    pub name: &'static str,
    /// The columns a read selects.
    pub columns: &'static str,
    /// The row decoder.
    pub decode: Decoder<T>,
    /// What the table's ids name.
    pub kind: std::marker::PhantomData<fn() -> K>,
}

impl<T, K: super::Kind> Table<T, K> {
    /// [`StoreError::NotFound`] naming row `id`.
    pub fn not_found(&self, id: &Id<K>) -> StoreError {
        StoreError::NotFound(format!("{} {id}", K::NAME))
    }
}

impl Store {
    /// Row `id` of table `t` ([`StoreError::NotFound`] if there is none).
    pub(super) async fn row_by_id<T, K: super::Kind>(
        &self,
        t: &Table<T, K>,
        id: &Id<K>,
    ) -> Result<T, StoreError> {
        let sql = format!("SELECT {} FROM {} WHERE id = $1", t.columns, t.name);
        let found = on_backend!(self, db => {
            let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(id.to_string())
                .fetch_optional(db.reader())
                .await?;
            row.as_ref().map(db.pick(&t.decode)).transpose()?
        });
        found.ok_or_else(|| t.not_found(id))
    }

    /// Rows of table `t` newest first, strictly older than `before_seq`, at most `limit`.
    pub(super) async fn rows_newest<T, K>(
        &self,
        t: &Table<T, K>,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<T>, StoreError> {
        let sql = format!(
            "SELECT {} FROM {} WHERE seq < $1 ORDER BY seq DESC LIMIT $2",
            t.columns, t.name
        );
        on_backend!(self, db => {
            let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(before_seq.unwrap_or(i64::MAX))
                .bind(i64::from(limit))
                .fetch_all(db.reader())
                .await?;
            Ok(found.iter().map(db.pick(&t.decode)).collect::<Result<_, _>>()?)
        })
    }

    /// Deletes row `id` of table `t` ([`StoreError::NotFound`] if there is none).
    pub(super) async fn delete_row<T, K: super::Kind>(
        &self,
        t: &Table<T, K>,
        id: &Id<K>,
    ) -> Result<(), StoreError> {
        let sql = format!("DELETE FROM {} WHERE id = $1", t.name);
        let n = on_backend!(self, db => {
            sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(id.to_string())
                .execute(db.writer())
                .await?
                .rows_affected()
        });
        if n == 0 {
            return Err(t.not_found(id));
        }
        Ok(())
    }
}
