//! Studies in the store, written once for both dialects: a study and all its jobs in one
//! submission transaction, reads, cancel and delete.

use std::collections::HashMap;

use super::jobs::{insert_job_row, replayed};
use super::resource::{Table, decoder};
use super::rows::{self, SPECTRA_COLUMNS, STUDY_COLUMNS, job_columns_of_j, same_body};
use super::{
    JobId, NewJob, NewStudy, SpectraRow, Store, StoreError, StudyId, StudyInserted, StudyRow,
    StudyRunRow, now_ms,
};

/// [`StoreError::NotFound`] unless study `$id` exists (read within `$tx` by `$db`'s locking
/// read, so its row stays locked until the end of `$tx` where the dialect locks rows);
/// returns from the enclosing function after rolling back otherwise.
macro_rules! study_exists_or_return {
    ($db:ident, $tx:ident, $id:expr) => {{
        let sql = format!("SELECT seq FROM studies WHERE id = $1{}", $db.lock_row());
        let seq: Option<i64> = sqlx::query_scalar(sqlx::AssertSqlSafe(sql))
            .bind($id.to_string())
            .fetch_optional(&mut *$tx)
            .await?;
        if seq.is_none() {
            $tx.rollback().await?;
            return Err(StoreError::NotFound(format!("study {}", $id)));
        }
    }};
}

/// The studies table, for the reads every resource table shares (`super::resource`).
const TABLE: Table<StudyRow, super::id::Study> = Table {
    name: "studies",
    columns: STUDY_COLUMNS,
    decode: decoder!(rows::study),
    kind: std::marker::PhantomData,
};

impl Store {
    /// Inserts a study and all its jobs in one transaction. The idempotency key works as for
    /// jobs (same key and same study: the existing study, nothing inserted; another study:
    /// [`StoreError::Conflict`]). Runs with equal keys share one job. The queue limit of
    /// single jobs does not apply: the study's own cap was checked at expansion.
    pub async fn insert_study(&self, study: NewStudy) -> Result<StudyInserted, StoreError> {
        on_backend!(self, db => {
            let mut tx = db.submit_tx().await?;
            if let Some(key) = &study.idempotency_key
                && let Some(row) = replayed!(tx, "studies", STUDY_COLUMNS, key, rows::study)
            {
                tx.rollback().await?;
                return same_body(row, &study.spec_json, |r| &r.spec_json)
                    .map(StudyInserted::Existing);
            }
            if let Some((optimisation, batch)) = &study.batch_of {
                let sql = format!(
                    "SELECT {STUDY_COLUMNS} FROM studies WHERE optimisation_id = $1 \
                     AND optimisation_batch = $2"
                );
                let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                    .bind(optimisation.to_string())
                    .bind(i64::try_from(*batch).unwrap_or(i64::MAX))
                    .fetch_optional(&mut *tx)
                    .await?;
                if let Some(row) = found.as_ref().map(rows::study).transpose()? {
                    tx.rollback().await?;
                    // A replayed search asks for the same batch; another one is a bug.
                    return same_body(row, &study.spec_json, |r| &r.spec_json)
                        .map(StudyInserted::Existing);
                }
            }
            let now = now_ms();
            let study_id = StudyId::new().to_string();
            let sql = format!(
                "INSERT INTO studies (id, name, spec_json, points_json, runs, idempotency_key, \
                 created_ms, optimisation_id, optimisation_batch) \
                 VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9) RETURNING {STUDY_COLUMNS}"
            );
            let row = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(study_id.clone())
                .bind(study.name)
                .bind(study.spec_json)
                .bind(study.points_json)
                .bind(i64::try_from(study.runs.len()).unwrap_or(i64::MAX))
                .bind(study.idempotency_key)
                .bind(now)
                .bind(study.batch_of.map(|(o, _)| o.to_string()))
                .bind(study.batch_of.map(|(_, b)| i64::try_from(b).unwrap_or(i64::MAX)))
                .fetch_one(&mut *tx)
                .await?;
            let row = rows::study(&row)?;
            let mut by_key: HashMap<String, String> = HashMap::new();
            for run in study.runs {
                let job_id = match by_key.get(&run.key) {
                    Some(id) => id.clone(),
                    None => {
                        let job: NewJob = run.job;
                        let id = insert_job_row!(tx, job, Some(study_id.clone()), now)
                            .id
                            .to_string();
                        by_key.insert(run.key.clone(), id.clone());
                        id
                    }
                };
                sqlx::query(
                    "INSERT INTO study_runs (study_id, point_index, seed_index, seed, point_key, \
                     job_id) VALUES ($1, $2, $3, $4, $5, $6)",
                )
                .bind(study_id.clone())
                .bind(i64::try_from(run.point).unwrap_or(i64::MAX))
                .bind(i64::try_from(run.seed_index).unwrap_or(i64::MAX))
                .bind(i64::try_from(run.seed).unwrap_or(i64::MAX))
                .bind(run.key)
                .bind(job_id)
                .execute(&mut *tx)
                .await?;
            }
            db.queue_changed(&mut tx).await?;
            tx.commit().await?;
            Ok(StudyInserted::Created(row))
        })
    }

    /// One study ([`StoreError::NotFound`] if there is none).
    pub async fn study(&self, id: &StudyId) -> Result<StudyRow, StoreError> {
        self.row_by_id(&TABLE, id).await
    }

    /// Studies newest first, strictly older than `before_seq`.
    pub async fn list_studies(
        &self,
        before_seq: Option<i64>,
        limit: u32,
    ) -> Result<Vec<StudyRow>, StoreError> {
        self.rows_newest(&TABLE, before_seq, limit).await
    }

    /// Every run of a study with its job, in (point, seed) order.
    pub async fn study_runs(&self, id: &StudyId) -> Result<Vec<StudyRunRow>, StoreError> {
        let sql = format!(
            "SELECT r.point_index, r.seed_index, r.seed, {} FROM study_runs r \
             JOIN jobs j ON j.id = r.job_id WHERE r.study_id = $1 \
             ORDER BY r.point_index, r.seed_index",
            job_columns_of_j()
        );
        on_backend!(self, db => {
            let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(id.to_string())
                .fetch_all(db.reader())
                .await?;
            Ok(found.iter().map(rows::study_run).collect::<Result<_, _>>()?)
        })
    }

    /// Every run with its job of each study in `ids`, in (study, point, seed) order: one
    /// query for a page of studies.
    pub async fn runs_of_studies(
        &self,
        ids: &[StudyId],
    ) -> Result<Vec<(StudyId, StudyRunRow)>, StoreError> {
        if ids.is_empty() {
            return Ok(Vec::new());
        }
        let placeholders: Vec<String> = (1..=ids.len()).map(|i| format!("${i}")).collect();
        let sql = format!(
            "SELECT r.study_id, r.point_index, r.seed_index, r.seed, {} FROM study_runs r \
             JOIN jobs j ON j.id = r.job_id WHERE r.study_id IN ({}) \
             ORDER BY r.study_id, r.point_index, r.seed_index",
            job_columns_of_j(),
            placeholders.join(", ")
        );
        on_backend!(self, db => {
            let mut q = sqlx::query(sqlx::AssertSqlSafe(sql));
            for id in ids {
                q = q.bind(id.to_string());
            }
            let found = q.fetch_all(db.reader()).await?;
            found
                .iter()
                .map(|r| {
                    let study: String = sqlx::Row::try_get(r, "study_id")?;
                    Ok((StudyId::from_column(&study, "study_id")?, rows::study_run(r)?))
                })
                .collect::<Result<_, StoreError>>()
        })
    }

    /// The spectra of every stored iteration of every job of study `id`, by job, each in
    /// iteration order: one query for the whole study.
    pub async fn study_spectra(
        &self,
        id: &StudyId,
    ) -> Result<HashMap<JobId, Vec<SpectraRow>>, StoreError> {
        let sql = format!(
            "SELECT job_id, {SPECTRA_COLUMNS} FROM iterations WHERE job_id IN \
             (SELECT job_id FROM study_runs WHERE study_id = $1) ORDER BY job_id, iteration"
        );
        let found: Vec<(JobId, SpectraRow)> = on_backend!(self, db => {
            let found = sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(id.to_string())
                .fetch_all(db.reader())
                .await?;
            found
                .iter()
                .map(|r| {
                    let job: String = sqlx::Row::try_get(r, "job_id")?;
                    Ok((JobId::from_column(&job, "job_id")?, rows::spectra(r)?))
                })
                .collect::<Result<_, StoreError>>()?
        });
        let mut by_job: HashMap<JobId, Vec<SpectraRow>> = HashMap::new();
        for (job, row) in found {
            by_job.entry(job).or_default().push(row);
        }
        Ok(by_job)
    }

    /// Cancels every queued job of a study at once and flags its running ones; the number of
    /// jobs affected.
    pub async fn cancel_study(&self, id: &StudyId) -> Result<u64, StoreError> {
        on_backend!(self, db => {
            let mut tx = db.write_tx().await?;
            study_exists_or_return!(db, tx, id);
            let changed: Vec<String> = sqlx::query_scalar(
                "UPDATE jobs SET status = CASE status WHEN 'queued' THEN 'cancelled' \
                 ELSE status END, \
                 finished_ms = CASE status WHEN 'queued' THEN $2 ELSE finished_ms END, \
                 cancel_requested = TRUE, updated_ms = $2 \
                 WHERE study_id = $1 AND status IN ('queued', 'running') RETURNING id",
            )
            .bind(id.to_string())
            .bind(now_ms())
            .fetch_all(&mut *tx)
            .await?;
            for job in &changed {
                db.job_changed(&mut tx, job).await?;
            }
            tx.commit().await?;
            Ok(changed.len() as u64)
        })
    }

    /// Deletes a study whose jobs have all finished, with its jobs and everything stored for
    /// them ([`StoreError::Conflict`] while a job is queued or running: cancel it first).
    pub async fn delete_study(&self, id: &StudyId) -> Result<(), StoreError> {
        on_backend!(self, db => {
            let mut tx = db.write_tx().await?;
            study_exists_or_return!(db, tx, id);
            let owner: Option<String> =
                sqlx::query_scalar("SELECT optimisation_id FROM studies WHERE id = $1")
                    .bind(id.to_string())
                    .fetch_one(&mut *tx)
                    .await?;
            if let Some(o) = owner {
                tx.rollback().await?;
                return Err(StoreError::Conflict(format!(
                    "study {id} is a batch of optimisation {o}: delete the optimisation"
                )));
            }
            let active: i64 = sqlx::query_scalar(
                "SELECT COUNT(*) FROM jobs WHERE study_id = $1 \
                 AND status IN ('queued', 'running')",
            )
            .bind(id.to_string())
            .fetch_one(&mut *tx)
            .await?;
            if active > 0 {
                tx.rollback().await?;
                return Err(StoreError::Conflict(format!(
                    "study {id} has {active} unfinished jobs: cancel it first"
                )));
            }
            sqlx::query("DELETE FROM studies WHERE id = $1")
                .bind(id.to_string())
                .execute(&mut *tx)
                .await?;
            tx.commit().await?;
            Ok(())
        })
    }
}
