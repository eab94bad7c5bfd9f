-- The MQTT outbox (docs/fleet.md "Delivery"). While armd publishes to a broker, every sorted
-- object's row and its entry here are written in one transaction: the trigger below runs inside
-- the INSERT of the row, whichever path records it (a placed object, a drop, a carry ended after
-- a restart, an import). The publisher sends entries in seq order with QoS 1 and deletes one only
-- when the broker has acknowledged it. An entry names its object rather than copying it, so the
-- message is the row as stored when it is sent.
-- AUTOINCREMENT: a seq is never reused, even after the newest entries were deleted, so the
-- order of sending is the order of commits across restarts.
CREATE TABLE outbox (
    seq         INTEGER PRIMARY KEY AUTOINCREMENT,
    object_id   INTEGER NOT NULL,
    enqueued_us INTEGER NOT NULL
);

-- Whether the trigger writes entries: set at every start (Store::set_outbox), on while armd is
-- configured to publish, so an armd without a broker keeps no outbox growing.
CREATE TABLE outbox_state (
    id      INTEGER PRIMARY KEY CHECK (id = 1),
    enabled INTEGER NOT NULL CHECK (enabled IN (0, 1))
);
INSERT INTO outbox_state (id, enabled) VALUES (1, 0);

-- julianday('now') is the statement's time to the millisecond: the commit's, for the lag.
CREATE TRIGGER objects_into_outbox AFTER INSERT ON objects
WHEN (SELECT enabled FROM outbox_state WHERE id = 1) = 1
BEGIN
    INSERT INTO outbox (object_id, enqueued_us)
    VALUES (NEW.id, CAST(round((julianday('now') - 2440587.5) * 86400000000.0) AS INTEGER));
END;
