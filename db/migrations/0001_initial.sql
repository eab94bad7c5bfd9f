-- Jobs and the objects they sorted. Times are integer microseconds since the Unix epoch (UTC),
-- lengths are millimetres, durations seconds; the column names say so.

CREATE TABLE jobs (
    id            INTEGER PRIMARY KEY,
    mode          INTEGER NOT NULL CHECK (mode IN (1, 2, 3)),
    parameters    TEXT    NOT NULL CHECK (json_valid(parameters)),
    started_at_us INTEGER NOT NULL,
    ended_at_us   INTEGER,
    status        TEXT    NOT NULL CHECK (status IN
                      ('running', 'completed', 'stopped', 'aborted', 'error', 'interrupted')),
    message       TEXT    NOT NULL DEFAULT '',
    -- Kept in step with the objects rows by the same transaction that inserts each row.
    short_count   INTEGER NOT NULL DEFAULT 0,
    tall_count    INTEGER NOT NULL DEFAULT 0,
    flagged_count INTEGER NOT NULL DEFAULT 0,
    dropped_count INTEGER NOT NULL DEFAULT 0
);

CREATE INDEX jobs_started ON jobs (started_at_us, id);
CREATE INDEX jobs_running ON jobs (status) WHERE status = 'running';

CREATE TABLE objects (
    id           INTEGER PRIMARY KEY,
    job_id       INTEGER NOT NULL REFERENCES jobs (id),
    time_us      INTEGER NOT NULL,
    mode         INTEGER NOT NULL CHECK (mode IN (1, 2, 3)),
    raw_samples  TEXT    NOT NULL CHECK (json_valid(raw_samples)),
    distance_mm  REAL    NOT NULL,
    height_mm    REAL    NOT NULL,
    class        TEXT    NOT NULL CHECK (class IN ('short', 'tall', 'unknown')),
    confidence   REAL    NOT NULL,
    destination  TEXT    NOT NULL,
    cycle_time_s REAL    NOT NULL,
    outcome      TEXT    NOT NULL CHECK (outcome IN ('placed', 'dropped', 'flagged')),
    -- Counting support (see docs/store.md): a row's cell is (mode, class, outcome, height_bin)
    -- with height_bin = floor(height_mm); cell_rank is its 1-based position in its cell ordered
    -- by (time_us, id). A filtered total is then a difference of ranks, not a row count.
    height_bin   INTEGER NOT NULL,
    cell_rank    INTEGER NOT NULL
);

-- One index per order field, holding every filtered column but the job: a page walks its order
-- field's index and checks the other conditions from the entry itself, and statistics read an
-- index alone, so neither touches the table for rows that do not match.
CREATE INDEX objects_time         ON objects (time_us, height_mm, class, outcome, mode);
CREATE INDEX objects_class_time   ON objects (class, time_us, height_mm, outcome, mode);
CREATE INDEX objects_height       ON objects (height_mm, time_us, class, outcome, mode);
CREATE INDEX objects_class_height ON objects (class, height_mm, time_us, outcome, mode);
CREATE INDEX objects_job          ON objects (job_id, time_us);
-- Covers both the rank look-ups and the exact count of a partly covered height bin.
CREATE INDEX objects_cell ON objects
    (mode, class, outcome, height_bin, time_us, cell_rank, height_mm);

-- Every cell that holds at least one object, so a total visits cells rather than rows.
CREATE TABLE object_cells (
    mode       INTEGER NOT NULL,
    class      TEXT    NOT NULL,
    outcome    TEXT    NOT NULL,
    height_bin INTEGER NOT NULL,
    PRIMARY KEY (mode, class, outcome, height_bin)
) WITHOUT ROWID;
