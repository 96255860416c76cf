-- Calibrations of the wear coefficient against two measured records of one site: the request
-- (records, traffic between them, track and traffic spec, seeds) and the fitted result.

CREATE TABLE calibrations (
    -- Insertion order; the opaque list cursor.
    seq               INTEGER PRIMARY KEY AUTOINCREMENT,
    -- Public id (UUID v4, text).
    id                TEXT    NOT NULL UNIQUE,
    name              TEXT    NOT NULL,
    -- The calibration request as normalised (JSON).
    request_json      TEXT    NOT NULL,
    -- The fit (JSON: K, interval, residual per band, fit quality).
    result_json       TEXT    NOT NULL,
    -- The fitted wear coefficient K, kg/(N m) (jobs use it through wear_calibration).
    coefficient       REAL    NOT NULL,
    created_ms        INTEGER NOT NULL
);
