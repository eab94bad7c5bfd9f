// The server's JSON, read into the shapes the panels use; the panels never read raw server JSON.
// Each field is read under the one name the server sends (docs/rest.md, /api/openapi.json). A
// field the page needs that is missing or of another kind is a contract violation: it is reported
// on the console under VIOLATION_PREFIX and counted in window.armdContract.violations (the
// browser tests fail on either), and the panel gets null for it, never a guess.

export const VIOLATION_PREFIX = 'contract:';

export const JOINTS = ['base', 'shoulder', 'elbow', 'wrist', 'wrist_rotate', 'gripper'];

export const JOINT_LABELS = {
  base: 'Base',
  shoulder: 'Shoulder',
  elbow: 'Elbow',
  wrist: 'Wrist pitch',
  wrist_rotate: 'Wrist rotate',
  gripper: 'Gripper',
};

const KINDS = {
  number: (value) => typeof value === 'number' && Number.isFinite(value),
  integer: (value) => Number.isInteger(value),
  string: (value) => typeof value === 'string',
  boolean: (value) => typeof value === 'boolean',
  object: (value) => value !== null && typeof value === 'object' && !Array.isArray(value),
  array: (value) => Array.isArray(value),
};

function shown(value) {
  if (value === undefined) return 'nothing';
  const text = JSON.stringify(value);
  return text.length > 60 ? `${text.slice(0, 57)}...` : text;
}

export function reportViolation(where, problem) {
  const counter = (globalThis.armdContract ??= { violations: 0 });
  counter.violations += 1;
  console.error(`${VIOLATION_PREFIX} ${where}: ${problem}`);
}

// One field under its one name. `kind` is a kind of KINDS, optionally with "|null" (the server
// sends null for "not known") and "|absent" (the server leaves the member out).
function field(source, where, name, kind) {
  const [base, ...also] = kind.split('|');
  if (!(name in source)) {
    if (!also.includes('absent')) reportViolation(`${where}.${name}`, `missing (expected ${kind})`);
    return null;
  }
  const value = source[name];
  if (value === null && also.includes('null')) return null;
  if (KINDS[base](value)) return value;
  reportViolation(`${where}.${name}`, `expected ${kind}, got ${shown(value)}`);
  return null;
}

// Every field of `shape` ({name: kind}) from `source`, or all null when it is not an object.
function read(source, where, shape) {
  const object = KINDS.object(source);
  if (!object) reportViolation(where, `expected an object, got ${shown(source)}`);
  return Object.fromEntries(Object.entries(shape).map(([name, kind]) => [name, object ? field(source, where, name, kind) : null]));
}

function list(source, where) {
  if (Array.isArray(source)) return source;
  reportViolation(where, `expected an array, got ${shown(source)}`);
  return [];
}

function nullable(source, where, reader) {
  return source === null ? null : reader(source, where);
}

// The shapes, named as docs/rest.md names them; each reader below reads exactly these fields.
const SHAPES = {
  link: { state: 'string', url: 'string', message: 'string', board: 'string', baud: 'integer|null' },
  device: { state: 'string', estop: 'boolean', moving: 'boolean' },
  joint: { name: 'string', angle_deg: 'number|null', pulse_us: 'number', min_deg: 'number', max_deg: 'number', moving: 'boolean' },
  gripper: { opening_mm: 'number|null', pulse_us: 'number', min_mm: 'number', max_mm: 'number', moving: 'boolean' },
  pose: { x_mm: 'number', y_mm: 'number', z_mm: 'number', pitch_deg: 'number', roll_deg: 'number' },
  ir: { raw: 'number', volts: 'number', distance_mm: 'number', t_ms: 'number', ambiguous: 'boolean', range: 'string' },
  job: { id: 'integer', mode: 'integer', status: 'string', step: 'string', message: 'string', count: 'integer|null', counts: 'object', started_at: 'string' },
  lease: { held: 'boolean', holder: 'string|absent', expires_in_ms: 'integer|absent' },
  leaseGrant: { lease_id: 'string', state: 'object' },
  poses: { poses: 'object', thresholds: 'object' },
  thresholds: { baseline_mm: 'number', tall_below_mm: 'number' },
  taughtPose: { joints_deg: 'array', gripper_mm: 'number' },
  armModel: { geometry: 'object', tool_mm: 'number', dh: 'array', joints: 'array', gripper: 'object', layout: 'object' },
  geometry: { base_height_mm: 'number', upper_arm_mm: 'number', forearm_mm: 'number', grip_mm: 'number' },
  dhRow: { a_mm: 'number', alpha_deg: 'number', d_mm: 'number', theta_offset_deg: 'number' },
  jointLimits: { name: 'string', min_deg: 'number', max_deg: 'number' },
  gripperLimits: { min_mm: 'number', max_mm: 'number' },
  page: { total: 'integer', rows: 'array' },
  stats: { counts: 'object', classes: 'array', histogram: 'array', mean_mm: 'number|null', stddev_mm: 'number|null', throughput_per_min: 'number|null' },
  statsClass: { class: 'string', count: 'integer' },
  histogramBin: { from_mm: 'number', to_mm: 'number', count: 'integer' },
  object: { id: 'integer', time: 'string', job_id: 'integer', mode: 'integer', class: 'string', height_mm: 'number', distance_mm: 'number', destination: 'string', cycle_ms: 'number', outcome: 'string' },
  carriedObject: { phase: 'string', fate: 'string', object_id: 'integer|absent', height_mm: 'number|absent' },
  port: { path: 'string', description: 'string' },
  baseline: { baseline_mm: 'number' },
  modes: { modes: 'array' },
  mode: { number: 'integer', name: 'string', summary: 'string', destinations: 'object', placement: 'string' },
  error: { code: 'string', message: 'string', field: 'string|absent', step: 'string|absent', zone: 'string|absent', link: 'string|absent' },
  supply: { budget_ma: 'integer', moving_ma: 'integer', planned_peak_ma: 'integer|null', measured_ma: 'number|null' },
  mqtt: { broker: 'string', cell: 'string', topic_prefix: 'string', page_url: 'string|null', connected: 'boolean', last_error: 'string|null', outbox: 'object' },
  mqttOutbox: { depth: 'integer', in_flight: 'integer', delivered_total: 'integer', dropped_total: 'integer', oldest_age_s: 'number', last_delivery_lag_s: 'number' },
  statics: { payload_g: 'number', joints: 'array', max_payload_g: 'number|null', limiting_joint: 'string|null', overloaded: 'string|absent' },
  staticsJoint: { name: 'string', torque_kgcm: 'number', rated_kgcm: 'number', ratio: 'number', within_rating: 'boolean' },
  workspace: { max_radius_mm: 'number', z_min_mm: 'number', z_max_mm: 'number', envelope: 'array' },
  envelopeBand: { z_min_mm: 'number', z_max_mm: 'number', radius_min_mm: 'number', radius_max_mm: 'number' },
  keepOut: { margin_mm: 'number', table: 'boolean', body_radius_mm: 'object', zones: 'array' },
  bodyRadii: { base: 'number', upper_arm: 'number', forearm: 'number', hand: 'number' },
  keepOutZone: { name: 'string', min_mm: 'array', max_mm: 'array' },
  firmware: { shipped: 'object|null', shipped_error: 'string|null', board: 'object|null', flash: 'object' },
  shippedImage: { version: 'string|null', bytes: 'integer' },
  boardFirmware: { version: 'string' },
  doctor: { ok: 'boolean', checks: 'array' },
  check: { name: 'string', ok: 'boolean', found: 'string', fix: 'string|null' },
  servoCalibration: { version: 'integer', joints: 'array', history: 'array', end_history: 'array' },
  calibratedJoint: { name: 'string', channel: 'integer', references: 'array', calibration: 'object', measured: 'boolean', range: 'object|null', reach_deg: 'array' },
  pulseRange: { min_us: 'number', max_us: 'number' },
  endRecord: { version: 'integer', at: 'string', joint: 'string', end: 'string', stop_us: 'number', before: 'object', after: 'object' },
  endMarked: { record: 'object', joint: 'object', eeprom: 'string' },
  reference: { angle_deg: 'number', looks_like: 'string', pose_deg: 'array', recorded_us: 'number|null' },
  servoMapping: { neutral_us: 'number', neutral_deg: 'number', us_per_deg: 'number', direction: 'integer', min_us: 'number', max_us: 'number' },
  calibrationRecord: { version: 'integer', at: 'string', joint: 'string', references: 'array', before: 'object', after: 'object' },
  sensorCalibration: { version: 'integer', gain: 'number|null', offset_v: 'number|null', typical: 'array', curve: 'array', ambiguous_below_mm: 'number', sweep: 'object', history: 'array', checks: 'array' },
  gaugeCheck: { at: 'string', sweep_version: 'integer', height_mm: 'number', measured_mm: 'number', error_mm: 'number', distance_mm: 'number', raised: 'boolean', within_tolerance: 'boolean' },
  sweep: { state: 'string', points: 'array', total: 'integer', record: 'object|null', baseline_mm: 'number|null', started_at: 'string|null', finished_at: 'string|null', error: 'object|null' },
  sweepPoint: { distance_mm: 'number', volts: 'number' },
  sweepRecord: { version: 'integer', at: 'string', gain: 'number', offset_v: 'number', fold_mm: 'number|null', rms_error_mm: 'number', max_error_mm: 'number', arm_time_s: 'number', points: 'array' },
  fittedPoint: { distance_mm: 'number', volts: 'number', fitted: 'boolean', residual_v: 'number', error_mm: 'number|null' },
  programs: { programs: 'array' },
  programSummary: { name: 'string', description: 'string', version: 'integer', saved_at: 'string', step_count: 'integer' },
  program: { name: 'string', description: 'string', version: 'integer', saved_at: 'string', steps: 'array' },
  programCheck: { ok: 'boolean', duration_s: 'number', peak_ma: 'number', budget_ma: 'number', torque_share: 'number', torque_joint: 'string', steps: 'array', failure: 'object|null' },
  checkedStep: { step: 'string', pass: 'array', kind: 'string', label: 'string|absent', start_s: 'number', duration_s: 'number', exact: 'boolean', peak_ma: 'number', torque_share: 'number', torque_joint: 'string', path_mm: 'array', end_angles_deg: 'array', end_gripper_mm: 'number' },
  checkFailure: { step: 'string', pass: 'array', code: 'string', message: 'string', zone: 'string|absent', link: 'string|absent' },
  programRun: { id: 'integer', program: 'string', version: 'integer', state: 'string', step_mode: 'boolean', step: 'string|null', pass: 'array', steps_done: 'integer', steps_total: 'integer', message: 'string', started_at: 'string', ended_at: 'string|null' },
  programRuns: { runs: 'array', total: 'integer' },
  flash: { state: 'string', port: 'string', phase: 'string', percent: 'integer', baud: 'integer|null', image_version: 'string|null', board_version: 'string|null', started_at: 'string|null', finished_at: 'string|null', avrdude_ms: 'integer|null', error: 'object|null' },
  fleet: { broker: 'object', cells: 'array' },
  fleetBroker: { url: 'string', connected: 'boolean', last_error: 'string|null' },
  fleetCell: { cell: 'string', online: 'boolean|null', link: 'string|null', job: 'object|null', objects_per_minute: 'integer', counts: 'object|null', page_url: 'string|null', last_seen: 'string' },
  fleetJob: { id: 'integer', mode: 'integer', status: 'string', step: 'string|null' },
  counts: { short: 'integer', tall: 'integer', flagged: 'integer', dropped: 'integer', sorted: 'integer' },
};

export function readLink(raw, where = 'link') {
  const link = read(raw, where, SHAPES.link);
  return { state: link.state ?? 'unknown', url: link.url || null, message: link.message || null,
    board: link.board ?? null, baud: link.baud ?? null };
}

export function readDevice(raw, where = 'device') {
  const device = read(raw, where, SHAPES.device);
  return { state: device.state ?? 'unknown', estop: device.estop === true, moving: device.moving === true };
}

export function readJoints(raw, where = 'joints') {
  return list(raw, where).map((joint, i) => read(joint, `${where}[${i}]`, SHAPES.joint));
}

export function readGripper(raw, where = 'gripper') {
  return read(raw, where, SHAPES.gripper);
}

export function readPose(raw, where = 'pose') {
  return nullable(raw, where, (pose) => read(pose, where, SHAPES.pose));
}

export function readIr(raw, where = 'ir') {
  const ir = read(raw, where, SHAPES.ir);
  return { ...ir, ambiguous: ir.ambiguous === true };
}

export function readJob(raw, where = 'job') {
  return nullable(raw, where, (source) => {
    const job = read(source, where, SHAPES.job);
    return { ...job, counts: job.counts ?? {}, message: job.message || null };
  });
}

export const ACTIVE_JOB = new Set(['running', 'paused', 'pausing', 'stopping', 'starting']);

export function readLease(raw, where = 'lease') {
  const lease = read(raw, where, SHAPES.lease);
  if (lease.held && lease.holder === null) reportViolation(`${where}.holder`, 'missing while the lease is held');
  return { held: lease.held === true, holder: lease.holder, expires_in_ms: lease.expires_in_ms };
}

// POST /api/lease: the id, and the lease's state (with its expiry) beside it.
export function readLeaseGrant(raw, where = 'POST /api/lease') {
  const grant = read(raw, where, SHAPES.leaseGrant);
  const state = grant.state ? readLease(grant.state, `${where}.state`) : { expires_in_ms: null };
  return { lease_id: grant.lease_id, expires_in_ms: state.expires_in_ms };
}

export function readStatus(raw, where = 'GET /api/status') {
  const status = read(raw, where, { link: 'object', device: 'object', joints: 'array', gripper: 'object', pose: 'object|null', ir: 'object|null', job: 'object|null', lease: 'object', supply: 'object', mqtt: 'object|null' });
  return {
    link: status.link && readLink(status.link, `${where}.link`),
    device: status.device && readDevice(status.device, `${where}.device`),
    joints: status.joints && readJoints(status.joints, `${where}.joints`),
    gripper: status.gripper && readGripper(status.gripper, `${where}.gripper`),
    pose: status.pose && readPose(status.pose, `${where}.pose`),
    ir: status.ir && readIr(status.ir, `${where}.ir`),
    job: status.job && readJob(status.job, `${where}.job`),
    lease: status.lease && readLease(status.lease, `${where}.lease`),
    supply: status.supply && readSupply(status.supply, `${where}.supply`),
    mqtt: status.mqtt && readMqtt(status.mqtt, `${where}.mqtt`),
  };
}

// The broker link (GET /api/status `mqtt`, docs/fleet.md): null unless armd publishes to one.
export function readMqtt(raw, where = 'mqtt') {
  const mqtt = read(raw, where, SHAPES.mqtt);
  return { ...mqtt, outbox: mqtt.outbox && read(mqtt.outbox, `${where}.outbox`, SHAPES.mqttOutbox) };
}

// The supply's figures (GET /api/status, the `supply` topic): mA throughout.
export function readSupply(raw, where = 'supply') {
  return read(raw, where, SHAPES.supply);
}

// POST /api/arm/statics: each joint's holding torque against its servo's rating, and the largest
// payload the pose can hold (null with the reason when it is already overloaded).
export function readStatics(raw, where = 'POST /api/arm/statics') {
  const statics = read(raw, where, SHAPES.statics);
  return {
    joints: list(statics.joints ?? [], `${where}.joints`).map((joint, i) => read(joint, `${where}.joints[${i}]`, SHAPES.staticsJoint)),
    max_payload_g: statics.max_payload_g,
    limiting_joint: statics.limiting_joint,
    overloaded: statics.overloaded,
  };
}

// GET /api/arm/workspace: the reach, and the envelope as bands of height with the radii the grip
// point reaches in each.
export function readWorkspace(raw, where = 'GET /api/arm/workspace') {
  const workspace = read(raw, where, SHAPES.workspace);
  return {
    max_radius_mm: workspace.max_radius_mm,
    bands: list(workspace.envelope ?? [], `${where}.envelope`).map((band, i) => read(band, `${where}.envelope[${i}]`, SHAPES.envelopeBand)),
  };
}

// The `joints` topic: the same three members as GET /api/status.
export function readArm(raw, where) {
  const arm = read(raw, where, { joints: 'array', gripper: 'object', pose: 'object|null' });
  return {
    joints: arm.joints && readJoints(arm.joints, `${where}.joints`),
    gripper: arm.gripper && readGripper(arm.gripper, `${where}.gripper`),
    pose: arm.pose && readPose(arm.pose, `${where}.pose`),
  };
}

// GET /api/poses: the taught poses by name (each with its joint angles and gripper opening) and
// the sorting thresholds.
export function readPoses(raw, where = 'GET /api/poses') {
  const answer = read(raw, where, SHAPES.poses);
  const poses = Object.entries(answer.poses ?? {}).map(([name, pose]) => ({ name, ...read(pose, `${where}.poses.${name}`, SHAPES.taughtPose) }));
  const thresholds = answer.thresholds ? read(answer.thresholds, `${where}.thresholds`, SHAPES.thresholds) : { baseline_mm: null, tall_below_mm: null };
  return { poses, thresholds };
}

// A rectangle of the layout (a bin, an area), or the round sorting area, by its centre.
function readRect(raw, where, round) {
  const shape = round ? { name: 'string', x_mm: 'number', y_mm: 'number', radius_mm: 'number' } : { name: 'string', x_mm: 'number', y_mm: 'number', width_mm: 'number', depth_mm: 'number' };
  const rect = read(raw, where, shape);
  const diameter = round ? (rect.radius_mm ?? 0) * 2 : null;
  return { name: rect.name ?? '', x_mm: rect.x_mm ?? 0, y_mm: rect.y_mm ?? 0, z_mm: 0, width_mm: diameter ?? rect.width_mm ?? 0, depth_mm: diameter ?? rect.depth_mm ?? 0, height_mm: 0, round };
}

// The table layout: the round sorting area, the bins and the placement areas.
function readLayout(raw, where) {
  const layout = read(raw, where, { sorting_area: 'object', bins: 'array', areas: 'array' });
  const rects = (group, key) => (group ?? []).map((rect, i) => readRect(rect, `${where}.${key}[${i}]`, false));
  return {
    sortingArea: layout.sorting_area && readRect(layout.sorting_area, `${where}.sorting_area`, true),
    bins: rects(layout.bins, 'bins'),
    areas: rects(layout.areas, 'areas'),
  };
}

// The arm model for the 3D view: a standard D-H chain (one row per joint, base to wrist rotate),
// the tool length past the last frame, the joint limits and the table layout.
export function readArmModel(raw, where = 'GET /api/arm/model') {
  const model = read(raw, where, SHAPES.armModel);
  const geometry = model.geometry ? read(model.geometry, `${where}.geometry`, SHAPES.geometry) : {};
  return {
    dh: list(model.dh ?? [], `${where}.dh`).map((row, i) => read(row, `${where}.dh[${i}]`, SHAPES.dhRow)),
    tool_mm: model.tool_mm ?? 0,
    base_height_mm: geometry.base_height_mm ?? 0,
    upper_arm_mm: geometry.upper_arm_mm ?? null,
    forearm_mm: geometry.forearm_mm ?? null,
    grip_mm: geometry.grip_mm ?? null,
    limits: (model.joints ?? []).map((joint, i) => read(joint, `${where}.joints[${i}]`, SHAPES.jointLimits)),
    gripper: model.gripper ? read(model.gripper, `${where}.gripper`, SHAPES.gripperLimits) : { min_mm: null, max_mm: null },
    ...(model.layout ? readLayout(model.layout, `${where}.layout`) : { sortingArea: null, bins: [], areas: [] }),
  };
}

export function readPage(raw, where = 'GET /api/objects') {
  const page = read(raw, where, SHAPES.page);
  return { total: page.total ?? 0, rows: page.rows ?? [] };
}

// Counts per class come from `classes[]`; the server's `counts` mixes classes with outcomes
// (placed, dropped, flagged), so only its total is taken from there.
export function readStats(raw, where = 'GET /api/objects/stats') {
  const stats = read(raw, where, SHAPES.stats);
  const classes = (stats.classes ?? []).map((entry, i) => read(entry, `${where}.classes[${i}]`, SHAPES.statsClass));
  const counts = Object.fromEntries(classes.map((entry) => [entry.class ?? '—', entry.count ?? 0]));
  if (stats.counts) counts.total = field(stats.counts, `${where}.counts`, 'total', 'integer') ?? 0;
  return {
    counts,
    histogram: (stats.histogram ?? []).map((bin, i) => read(bin, `${where}.histogram[${i}]`, SHAPES.histogramBin)),
    mean_mm: stats.mean_mm,
    stddev_mm: stats.stddev_mm,
    throughput_per_min: stats.throughput_per_min,
  };
}

export function readObject(raw, where = 'object') {
  const object = read(raw, where, SHAPES.object);
  return { ...object, job: object.job_id };
}

// The `carried_object` topic: the object found in the jaws when a job starts.
export function readCarriedObject(raw, where = 'carried_object') {
  return read(raw, where, SHAPES.carriedObject);
}

export function readPorts(raw, where = 'GET /api/ports') {
  return list(raw, where).map((port, i) => read(port, `${where}[${i}]`, SHAPES.port));
}

// GET /api/modes: the sort modes, as the server's one table lists them.
export function readModes(raw, where = 'GET /api/modes') {
  return list(read(raw, where, SHAPES.modes).modes, `${where}.modes`).map((mode, i) => read(mode, `${where}.modes[${i}]`, SHAPES.mode));
}

export function readBaseline(raw, where = 'POST /api/calibration/baseline') {
  return read(raw, where, SHAPES.baseline).baseline_mm;
}

// GET /api/keep-out and the answers of its changes: the margin, whether the table counts, the
// body's radii and every zone, its corners as [x, y, z] in mm.
export function readKeepOut(raw, where = 'GET /api/keep-out') {
  const keepOut = read(raw, where, SHAPES.keepOut);
  const corner = (value, at) => {
    if (Array.isArray(value) && value.length === 3 && value.every(KINDS.number)) return value;
    reportViolation(at, `expected [x, y, z] in mm, got ${shown(value)}`);
    return null;
  };
  return {
    margin_mm: keepOut.margin_mm,
    table: keepOut.table === true,
    body: keepOut.body_radius_mm && read(keepOut.body_radius_mm, `${where}.body_radius_mm`, SHAPES.bodyRadii),
    zones: list(keepOut.zones ?? [], `${where}.zones`).map((raw, i) => {
      const zone = read(raw, `${where}.zones[${i}]`, SHAPES.keepOutZone);
      return { name: zone.name, min_mm: corner(zone.min_mm, `${where}.zones[${i}].min_mm`), max_mm: corner(zone.max_mm, `${where}.zones[${i}].max_mm`) };
    }).filter((zone) => zone.name && zone.min_mm && zone.max_mm),
  };
}

// A flash (POST /api/firmware/flash, the `firmware` topic): its state, avrdude's step and how far
// it is, and the outcome.
export function readFlash(raw, where = 'firmware') {
  const flash = read(raw, where, SHAPES.flash);
  return { ...flash, error: flash.error && read(flash.error, `${where}.error`, SHAPES.error) };
}

// GET /api/firmware: the image this armd flashes, what the board last said it runs, the last flash.
export function readFirmware(raw, where = 'GET /api/firmware') {
  const firmware = read(raw, where, SHAPES.firmware);
  return {
    shipped: firmware.shipped && read(firmware.shipped, `${where}.shipped`, SHAPES.shippedImage),
    shippedError: firmware.shipped_error,
    board: firmware.board && read(firmware.board, `${where}.board`, SHAPES.boardFirmware),
    flash: firmware.flash && readFlash(firmware.flash, `${where}.flash`),
  };
}

// GET /api/doctor: the board's checks, each with what it found and, when it failed, what to do.
export function readDoctor(raw, where = 'GET /api/doctor') {
  const doctor = read(raw, where, SHAPES.doctor);
  return { ok: doctor.ok === true, checks: (doctor.checks ?? []).map((check, i) => read(check, `${where}.checks[${i}]`, SHAPES.check)) };
}

// One joint of the servos' calibration: its two reference poses (what the arm looks like in each,
// the pose to draw, the pulse recorded there), the calibration in effect, and how far it reaches.
export function readCalibratedJoint(raw, where = 'joint') {
  const joint = read(raw, where, SHAPES.calibratedJoint);
  return {
    ...joint,
    references: list(joint.references ?? [], `${where}.references`).map((ref, i) => read(ref, `${where}.references[${i}]`, SHAPES.reference)),
    calibration: joint.calibration && read(joint.calibration, `${where}.calibration`, SHAPES.servoMapping),
    range: nullable(joint.range, `${where}.range`, (range, at) => read(range, at, SHAPES.pulseRange)),
  };
}

function readEndRecord(raw, where) {
  const record = read(raw, where, SHAPES.endRecord);
  return { ...record, before: read(record.before, `${where}.before`, SHAPES.pulseRange), after: read(record.after, `${where}.after`, SHAPES.pulseRange) };
}

// POST /api/calibration/servos/{joint}/ends: the end marked, the joint as it is now, and whether
// the board's EEPROM took the range ("written") or why not.
export function readEndMarked(raw, where = 'POST /api/calibration/servos/{joint}/ends') {
  const marked = read(raw, where, SHAPES.endMarked);
  return {
    record: marked.record && readEndRecord(marked.record, `${where}.record`),
    joint: marked.joint && readCalibratedJoint(marked.joint, `${where}.joint`),
    eeprom: marked.eeprom,
  };
}

// GET /api/calibration/servos: every joint, the version in effect, and the history, newest last.
export function readServoCalibration(raw, where = 'GET /api/calibration/servos') {
  const all = read(raw, where, SHAPES.servoCalibration);
  return {
    version: all.version,
    joints: list(all.joints ?? [], `${where}.joints`).map((joint, i) => readCalibratedJoint(joint, `${where}.joints[${i}]`)),
    history: list(all.history ?? [], `${where}.history`).map((record, i) => read(record, `${where}.history[${i}]`, SHAPES.calibrationRecord)),
    endHistory: list(all.end_history ?? [], `${where}.end_history`).map((record, i) => readEndRecord(record, `${where}.end_history[${i}]`)),
  };
}

// POST /api/calibration/servos/{joint}: the record saved and the joint as it is now.
export function readCalibrationSaved(raw, where = 'POST /api/calibration/servos/{joint}') {
  const saved = read(raw, where, { record: 'object', joint: 'object' });
  return {
    record: saved.record && read(saved.record, `${where}.record`, SHAPES.calibrationRecord),
    joint: saved.joint && readCalibratedJoint(saved.joint, `${where}.joint`),
  };
}

// One saved sweep: the fit, its residuals, and every point with its error through the fit.
export function readSweepRecord(raw, where = 'record') {
  const record = read(raw, where, SHAPES.sweepRecord);
  return { ...record, points: list(record.points ?? [], `${where}.points`).map((p, i) => read(p, `${where}.points[${i}]`, SHAPES.fittedPoint)) };
}

// The `sensor_sweep` topic and POST /api/calibration/sensor/sweep: the points read so far and,
// once saved, the fit.
export function readSweep(raw, where = 'sensor_sweep') {
  const sweep = read(raw, where, SHAPES.sweep);
  return {
    ...sweep,
    points: list(sweep.points ?? [], `${where}.points`).map((p, i) => read(p, `${where}.points[${i}]`, SHAPES.sweepPoint)),
    record: sweep.record && readSweepRecord(sweep.record, `${where}.record`),
    error: sweep.error && read(sweep.error, `${where}.error`, SHAPES.error),
  };
}

function readCurve(raw, where) {
  return list(raw ?? [], where).map((pair, i) => {
    const ok = Array.isArray(pair) && pair.length === 2 && pair.every((v) => KINDS.number(v));
    if (!ok) reportViolation(`${where}[${i}]`, `expected [distance_mm, volts], got ${shown(pair)}`);
    return ok ? { distance_mm: pair[0], volts: pair[1] } : null;
  }).filter(Boolean);
}

// GET /api/calibration/sensor: the curve in effect beside the typical one, the sweep, the history.
export function readSensorCalibration(raw, where = 'GET /api/calibration/sensor') {
  const all = read(raw, where, SHAPES.sensorCalibration);
  return {
    ...all,
    typical: readCurve(all.typical, `${where}.typical`),
    curve: readCurve(all.curve, `${where}.curve`),
    sweep: all.sweep && readSweep(all.sweep, `${where}.sweep`),
    history: list(all.history ?? [], `${where}.history`).map((r, i) => readSweepRecord(r, `${where}.history[${i}]`)),
    checks: list(all.checks ?? [], `${where}.checks`).map((c, i) => readGaugeCheck(c, `${where}.checks[${i}]`)),
  };
}

// A gauge block measured as a sort would: the height given, the one measured, the error.
export function readGaugeCheck(raw, where = 'POST /api/calibration/sensor/check') {
  return read(raw, where, SHAPES.gaugeCheck);
}

// A program's steps: each an object with exactly one kind (its fields below) and an optional
// label. The editor keeps them in this shape, which is also the PUT body and the file format.
export const STEP_KINDS = {
  move_joints: { angles_deg: 'array', gripper_mm: 'number|absent' },
  move_pose: { x_mm: 'number', y_mm: 'number', z_mm: 'number', pitch_deg: 'number', roll_deg: 'number|absent', path: 'string|absent' },
  gripper: { action: 'string|absent', opening_mm: 'number|absent' },
  wait: { duration_s: 'number' },
  wait_ir: { below_mm: 'number|absent', above_mm: 'number|absent', timeout_s: 'number' },
  repeat: { times: 'integer', steps: 'array' },
  sort_cycle: { mode: 'integer', until_empty_s: 'number|absent' },
  speed: { percent: 'number' },
};

export function stepKind(step) {
  return KINDS.object(step) ? Object.keys(step).find((key) => key in STEP_KINDS) ?? null : null;
}

// The steps as the server stores them, nested repeats included, with only the fields it sent.
export function readProgramSteps(raw, where) {
  return list(raw, where).map((source, i) => {
    const at = `${where}[${i}]`;
    const kind = stepKind(source);
    if (!kind) {
      reportViolation(at, `expected a step of one of ${Object.keys(STEP_KINDS).join(', ')}, got ${shown(source)}`);
      return null;
    }
    const fields = read(source[kind], `${at}.${kind}`, STEP_KINDS[kind]);
    const body = Object.fromEntries(Object.entries(fields).filter(([, value]) => value !== null));
    if (kind === 'repeat') body.steps = readProgramSteps(body.steps ?? [], `${at}.repeat.steps`);
    const label = field(source, at, 'label', 'string|absent');
    return label === null ? { [kind]: body } : { [kind]: body, label };
  }).filter(Boolean);
}

// GET /api/programs: every saved program's latest version, in brief.
export function readProgramSummaries(raw, where = 'GET /api/programs') {
  return list(read(raw, where, SHAPES.programs).programs ?? [], `${where}.programs`).map((summary, i) => read(summary, `${where}.programs[${i}]`, SHAPES.programSummary));
}

// GET and PUT /api/programs/{name}: one version of a program, its steps in the file's shape.
export function readProgram(raw, where = 'GET /api/programs/{name}') {
  const program = read(raw, where, SHAPES.program);
  return { ...program, steps: readProgramSteps(program.steps ?? [], `${where}.steps`) };
}

function readPoints(raw, where) {
  return list(raw ?? [], where).filter((point, i) => {
    const ok = Array.isArray(point) && point.length === 3 && point.every(KINDS.number);
    if (!ok) reportViolation(`${where}[${i}]`, `expected [x, y, z] in mm, got ${shown(point)}`);
    return ok;
  });
}

// POST /api/programs/check: the whole program's time and peak current against the budget, and
// each step (one per pass of a repeat) up to the first that fails, with the grip point's path and
// the pose it ends in.
export function readProgramCheck(raw, where = 'POST /api/programs/check') {
  const check = read(raw, where, SHAPES.programCheck);
  const steps = list(check.steps ?? [], `${where}.steps`).map((source, i) => {
    const step = read(source, `${where}.steps[${i}]`, SHAPES.checkedStep);
    const angles = step.end_angles_deg;
    const anglesOk = Array.isArray(angles) && angles.length === 5 && angles.every(KINDS.number);
    if (!anglesOk) reportViolation(`${where}.steps[${i}].end_angles_deg`, `expected 5 angles, got ${shown(angles)}`);
    return { ...step, path_mm: readPoints(step.path_mm, `${where}.steps[${i}].path_mm`), end_angles_deg: anglesOk ? angles : null };
  });
  return { ...check, ok: check.ok === true, steps, failure: check.failure && read(check.failure, `${where}.failure`, SHAPES.checkFailure) };
}

// The states a run goes through, as the page words them; a state outside this table is a
// contract violation.
export const RUN_STATES = {
  running: 'running',
  pausing: 'pausing after this step',
  paused: 'paused',
  stopping: 'stopping after this step',
  completed: 'completed',
  stopped: 'stopped',
  aborted: 'aborted',
  error: 'failed',
  interrupted: 'interrupted (armd stopped during it)',
};

export const ACTIVE_RUN = new Set(['running', 'pausing', 'paused', 'stopping']);

// A program's run (the `program_run` topic, POST .../run and the steering answers).
export function readProgramRun(raw, where = 'program_run') {
  const run = read(raw, where, SHAPES.programRun);
  if (run.state !== null && !(run.state in RUN_STATES)) reportViolation(`${where}.state`, `unknown run state ${shown(run.state)}`);
  return run;
}

// GET /api/program-runs: the runs, newest first, and how many there are.
export function readProgramRuns(raw, where = 'GET /api/program-runs') {
  const runs = read(raw, where, SHAPES.programRuns);
  return { total: runs.total ?? 0, runs: list(runs.runs ?? [], `${where}.runs`).map((run, i) => readProgramRun(run, `${where}.runs[${i}]`)) };
}

// Every error answer: {"error": {code, message, field?, step?}}, field naming the member at
// fault, step the program's step that a run was refused for.
export function readErrorBody(raw, where) {
  const body = read(raw, where, { error: 'object' });
  return body.error ? read(body.error, `${where}.error`, SHAPES.error) : { code: null, message: null, field: null, step: null };
}

// The plant view (`armd fleet serve`: GET /api/fleet, the `fleet` topic; docs/fleet.md "Plant
// view"): the view's broker, and every cell with what has not arrived yet as null.
export function readFleet(raw, where = 'GET /api/fleet') {
  const fleet = read(raw, where, SHAPES.fleet);
  return {
    broker: fleet.broker && read(fleet.broker, `${where}.broker`, SHAPES.fleetBroker),
    cells: list(fleet.cells ?? [], `${where}.cells`).map((cell, i) => readFleetCell(cell, `${where}.cells[${i}]`)),
  };
}

function readFleetCell(raw, where) {
  const cell = read(raw, where, SHAPES.fleetCell);
  return {
    ...cell,
    job: nullable(cell.job, `${where}.job`, (job, at) => read(job, at, SHAPES.fleetJob)),
    counts: nullable(cell.counts, `${where}.counts`, (counts, at) => read(counts, at, SHAPES.counts)),
  };
}
