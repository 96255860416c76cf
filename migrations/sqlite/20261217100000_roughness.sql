-- Measured roughness records (EN 15610 processing): the raw file as uploaded, the processing
-- parameters and the resulting spectrum report, so a record can be reprocessed and jobs can
-- start from it.

CREATE TABLE roughness_records (
    -- Insertion order; the opaque list cursor.
    seq               INTEGER PRIMARY KEY AUTOINCREMENT,
    -- Public id (UUID v4, text).
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    -- The processing parameters (JSON, every step's).
    params_json       TEXT    NOT NULL,
    -- The raw record file as uploaded (bytes).
    raw               BLOB    NOT NULL,
    -- The processed report (JSON: record summary, spike report, spectrum, limit, exceedance).
    report_json       TEXT    NOT NULL,
    samples           INTEGER NOT NULL CHECK (samples >= 3),
    dx_m              REAL    NOT NULL,
    length_m          REAL    NOT NULL,
    -- Largest level minus ISO 3095 limit over the estimated bands, dB.
    max_exceedance_db REAL,
    created_ms        INTEGER NOT NULL
);
