-- Programs the operator teaches and replays (docs/programs.md). Every save is a new version and
-- versions are never rewritten, so a run names exactly what it ran. Times in microseconds.

CREATE TABLE programs (
    id         INTEGER PRIMARY KEY,
    name       TEXT    NOT NULL UNIQUE
);

CREATE TABLE program_versions (
    program_id  INTEGER NOT NULL REFERENCES programs (id) ON DELETE CASCADE,
    version     INTEGER NOT NULL CHECK (version >= 1),
    description TEXT    NOT NULL DEFAULT '',
    -- The steps as the program's JSON file holds them.
    steps       TEXT    NOT NULL CHECK (json_valid(steps) AND json_type(steps) = 'array'),
    saved_at_us INTEGER NOT NULL,
    PRIMARY KEY (program_id, version)
);

-- A run keeps the program's name and version as text and numbers rather than a reference, so a
-- deleted program's runs keep their record.
CREATE TABLE program_runs (
    id            INTEGER PRIMARY KEY,
    program       TEXT    NOT NULL,
    version       INTEGER NOT NULL,
    step_mode     INTEGER NOT NULL DEFAULT 0 CHECK (step_mode IN (0, 1)),
    steps_total   INTEGER NOT NULL,
    started_at_us INTEGER NOT NULL,
    ended_at_us   INTEGER,
    status        TEXT    NOT NULL CHECK (status IN
                      ('running', 'completed', 'stopped', 'aborted', 'error', 'interrupted')),
    message       TEXT    NOT NULL DEFAULT ''
);

CREATE INDEX program_runs_started ON program_runs (started_at_us, id);

-- Each step a run executed: its address in the program ("3.2"), the passes of the repeats
-- around it (a JSON array), and how it ended. A sort cycle's objects are under its job.
CREATE TABLE program_run_steps (
    run_id        INTEGER NOT NULL REFERENCES program_runs (id),
    seq           INTEGER NOT NULL,
    step          TEXT    NOT NULL,
    pass          TEXT    NOT NULL CHECK (json_valid(pass)),
    kind          TEXT    NOT NULL,
    started_at_us INTEGER NOT NULL,
    ended_at_us   INTEGER,
    outcome       TEXT    CHECK (outcome IS NULL OR outcome IN ('done', 'failed', 'cancelled')),
    message       TEXT    NOT NULL DEFAULT '',
    job_id        INTEGER REFERENCES jobs (id),
    PRIMARY KEY (run_id, seq)
);
