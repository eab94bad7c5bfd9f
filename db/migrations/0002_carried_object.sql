-- The object in the gripper, from the moment a pick starts until its release has finished; at
-- most one. A restarted armd reads it to finish or account for a placement a crash cut off
-- (docs/sorting.md, "An object in the jaws"). Lengths in millimetres, times in microseconds.

CREATE TABLE carried_object (
    slot           INTEGER PRIMARY KEY CHECK (slot = 1),
    job_id         INTEGER NOT NULL REFERENCES jobs (id),
    -- picked: the pick has begun (the jaws may be open or closed); carrying: it came away from
    -- the sorting area; releasing: its placed row is written and the jaws are to open.
    phase          TEXT    NOT NULL CHECK (phase IN ('picked', 'carrying', 'releasing')),
    measured_at_us INTEGER NOT NULL,
    raw_samples    TEXT    NOT NULL CHECK (json_valid(raw_samples)),
    distance_mm    REAL    NOT NULL,
    height_mm      REAL    NOT NULL,
    class          TEXT    NOT NULL CHECK (class IN ('short', 'tall')),
    confidence     REAL    NOT NULL,
    -- Both set together when the phase becomes releasing: the placed row, and the five joint
    -- angles at the release point (radians, a JSON array).
    placed_id      INTEGER REFERENCES objects (id),
    release_joints_rad TEXT    CHECK (release_joints_rad IS NULL OR json_valid(release_joints_rad)),
    CHECK ((phase = 'releasing') = (placed_id IS NOT NULL AND release_joints_rad IS NOT NULL))
);
