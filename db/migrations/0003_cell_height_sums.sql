-- Statistics from the cells (docs/store.md "Statistics"). Beside its rank, every object carries
-- the sums of height_mm and of height_mm squared over its cell's objects up to and including
-- itself, in the cell's (time_us, id) order, which is cell_rank's. A class's mean and deviation
-- over [from, to) are then differences of two such sums per cell, as its count is a difference
-- of two ranks, and no statistics has to read the matching rows.

ALTER TABLE objects ADD COLUMN cell_height_sum    REAL NOT NULL DEFAULT 0;
ALTER TABLE objects ADD COLUMN cell_height_sq_sum REAL NOT NULL DEFAULT 0;

UPDATE objects
SET cell_height_sum = sums.height_sum, cell_height_sq_sum = sums.height_sq_sum
FROM (SELECT id,
             sum(height_mm) OVER cell AS height_sum,
             sum(height_mm * height_mm) OVER cell AS height_sq_sum
      FROM objects
      WINDOW cell AS (PARTITION BY mode, class, outcome, height_bin ORDER BY cell_rank
                      ROWS BETWEEN UNBOUNDED PRECEDING AND CURRENT ROW)) AS sums
WHERE objects.id = sums.id;
