// The server's JSON shapes, read into the shapes the panels use. docs/rest.md names the fields
// but not every nesting, so this is the one module that knows them; the panels never read raw
// server JSON.

export const JOINTS = ['base', 'shoulder', 'elbow', 'wrist', 'wrist_rotate', 'gripper'];

export const JOINT_LABELS = {
  base: 'Base',
  shoulder: 'Shoulder',
  elbow: 'Elbow',
  wrist: 'Wrist pitch',
  wrist_rotate: 'Wrist rotate',
  gripper: 'Gripper',
};

function num(source, ...keys) {
  for (const key of keys) {
    const value = key.split('.').reduce((object, part) => object?.[part], source);
    if (typeof value === 'number' && Number.isFinite(value)) return value;
  }
  return null;
}

function text(source, ...keys) {
  for (const key of keys) {
    const value = source?.[key];
    if (typeof value === 'string' && value) return value;
  }
  return null;
}

export function readLink(raw) {
  if (typeof raw === 'string') return { state: raw, url: null, message: null };
  return {
    state: text(raw, 'state', 'status') ?? 'unknown',
    url: text(raw, 'url', 'device'),
    message: text(raw, 'message', 'error', 'reason'),
  };
}

export function readDevice(raw) {
  const state = typeof raw === 'string' ? raw : text(raw, 'state', 'status') ?? 'unknown';
  const estop = raw?.estop === true || raw?.estopped === true || /e-?stop/i.test(state);
  return { state, estop };
}

function readJoint(raw, index) {
  const name = text(raw, 'name', 'joint') ?? JOINTS[index];
  return {
    name,
    angle_deg: num(raw, 'angle_deg', 'position_deg'),
    target_deg: num(raw, 'target_deg'),
    pulse_us: num(raw, 'pulse_us'),
    min_deg: num(raw, 'min_deg', 'limits.min_deg', 'limit_min_deg'),
    max_deg: num(raw, 'max_deg', 'limits.max_deg', 'limit_max_deg'),
    moving: raw?.moving === true,
  };
}

export function readJoints(raw) {
  const list = Array.isArray(raw) ? raw : Array.isArray(raw?.joints) ? raw.joints : [];
  return list.map(readJoint);
}

export function readGripper(raw) {
  return {
    opening_mm: num(raw, 'opening_mm', 'position_mm'),
    pulse_us: num(raw, 'pulse_us'),
    min_mm: num(raw, 'min_mm', 'limits.min_mm', 'closed_mm'),
    max_mm: num(raw, 'max_mm', 'limits.max_mm', 'open_mm'),
  };
}

export function readPose(raw) {
  return {
    x_mm: num(raw, 'x_mm'),
    y_mm: num(raw, 'y_mm'),
    z_mm: num(raw, 'z_mm'),
    pitch_deg: num(raw, 'pitch_deg'),
    roll_deg: num(raw, 'roll_deg'),
  };
}

export function readIr(raw) {
  return {
    raw: num(raw, 'raw'),
    volts: num(raw, 'volts'),
    distance_mm: num(raw, 'distance_mm'),
    t_ms: num(raw, 't_ms', 't'),
    ambiguous: raw?.ambiguous === true,
  };
}

export function readJob(raw) {
  if (!raw || typeof raw !== 'object') return null;
  const job = raw.job && typeof raw.job === 'object' ? raw.job : raw;
  return {
    id: job.id ?? job.job_id ?? null,
    mode: num(job, 'mode'),
    status: text(job, 'status', 'state') ?? 'unknown',
    step: text(job, 'step', 'current_step', 'phase'),
    message: text(job, 'message', 'reason', 'error'),
    counts: job.counts && typeof job.counts === 'object' ? job.counts : {},
    count: num(job, 'count', 'params.count', 'parameters.count'),
    started: job.started_at ?? job.start ?? job.started ?? null,
  };
}

export const ACTIVE_JOB = new Set(['running', 'paused', 'pausing', 'stopping', 'starting']);

export function readLease(raw) {
  if (!raw || typeof raw !== 'object') return { held: false, holder: null, expires_in_ms: null };
  const holder = text(raw, 'holder', 'client', 'held_by', 'owner');
  return {
    held: raw.held === true || Boolean(holder) || Boolean(raw.lease_id),
    holder,
    expires_in_ms: num(raw, 'expires_in_ms'),
  };
}

// POST /api/lease: rest.md names `{lease_id, expires_in_ms}`; the server nests the expiry in the
// lease's `state` beside the id.
export function readLeaseGrant(raw) {
  return {
    lease_id: text(raw, 'lease_id'),
    expires_in_ms: num(raw, 'expires_in_ms', 'state.expires_in_ms'),
  };
}

export function readStatus(raw) {
  return {
    link: readLink(raw?.link),
    device: readDevice(raw?.device),
    joints: readJoints(raw?.joints),
    gripper: readGripper(raw?.gripper),
    pose: readPose(raw?.pose),
    ir: raw?.ir ? readIr(raw.ir) : null,
    job: readJob(raw?.job),
    lease: readLease(raw?.lease),
  };
}

export function readThresholds(raw) {
  const source = raw?.thresholds ?? raw ?? {};
  return {
    baseline_mm: num(source, 'baseline_mm', 'empty_mm', 'empty_baseline_mm'),
    tall_below_mm: num(source, 'tall_below_mm', 'tall_mm', 'threshold_mm', 'short_tall_mm', 'tall_threshold_mm'),
  };
}

// Pose names the server knows, whether it lists them as an object keyed by name or an array.
export function readPoseNames(raw) {
  const poses = raw?.poses ?? raw ?? {};
  const names = [];
  const visit = (value, prefix) => {
    if (Array.isArray(value)) value.forEach((item, i) => names.push(item?.name ?? `${prefix}${i}`));
    else if (value && typeof value === 'object') {
      for (const [key, inner] of Object.entries(value)) {
        if (key === 'thresholds') continue;
        const isPose = inner && typeof inner === 'object' && !Array.isArray(inner) && (inner.angles_deg || inner.joints_deg || inner.x_mm !== undefined);
        if (isPose || !inner || typeof inner !== 'object') names.push(`${prefix}${key}`);
        else visit(inner, `${prefix}${key}.`);
      }
    }
  };
  visit(poses, '');
  return names.filter((name) => typeof name === 'string');
}

function readDhRow(raw) {
  return {
    a_mm: num(raw, 'a_mm') ?? 0,
    alpha_deg: num(raw, 'alpha_deg') ?? 0,
    d_mm: num(raw, 'd_mm') ?? 0,
    theta_offset_deg: num(raw, 'theta_offset_deg', 'theta_deg', 'offset_deg') ?? 0,
  };
}

function readRect(raw, index, fallbackName) {
  return {
    name: text(raw, 'name', 'class', 'id') ?? `${fallbackName} ${index + 1}`,
    x_mm: num(raw, 'x_mm', 'center.x_mm', 'centre.x_mm') ?? 0,
    y_mm: num(raw, 'y_mm', 'center.y_mm', 'centre.y_mm') ?? 0,
    z_mm: num(raw, 'z_mm') ?? 0,
    width_mm: num(raw, 'width_mm', 'size_x_mm', 'diameter_mm') ?? (num(raw, 'radius_mm') ?? 30) * 2,
    depth_mm: num(raw, 'depth_mm', 'size_y_mm', 'diameter_mm') ?? (num(raw, 'radius_mm') ?? 30) * 2,
    height_mm: num(raw, 'height_mm') ?? 0,
    round: num(raw, 'radius_mm', 'diameter_mm') !== null,
  };
}

function listOf(value) {
  if (Array.isArray(value)) return value;
  if (value && typeof value === 'object') return Object.entries(value).map(([name, item]) => ({ name, ...item }));
  return [];
}

// The arm model for the 3D view: a standard D-H chain (one row per joint, base to wrist rotate),
// the tool length past the last frame, the joint limits and the table layout.
export function readArmModel(raw) {
  const geometry = raw?.geometry ?? raw ?? {};
  const rows = listOf(raw?.dh ?? raw?.dh_parameters ?? geometry.dh);
  const limits = listOf(raw?.joints ?? raw?.limits).map((joint, i) => readJoint(joint, i));
  const layout = raw?.layout ?? raw?.table ?? {};
  const sorting = layout.sorting_area ?? layout.sorting ?? null;
  return {
    dh: rows.map(readDhRow),
    tool_mm: num(raw, 'tool_mm', 'tool.d_mm', 'tool.length_mm', 'geometry.grip_mm', 'geometry.wrist_to_grip_mm') ?? 0,
    base_height_mm: num(geometry, 'base_height_mm') ?? 0,
    upper_arm_mm: num(geometry, 'upper_arm_mm', 'shoulder_to_elbow_mm'),
    forearm_mm: num(geometry, 'forearm_mm', 'elbow_to_wrist_mm'),
    grip_mm: num(geometry, 'grip_mm', 'wrist_to_grip_mm'),
    limits,
    gripper: readGripper(raw?.gripper),
    sortingArea: sorting ? readRect(sorting, 0, 'Sorting area') : null,
    bins: listOf(layout.bins ?? layout.buckets).map((bin, i) => readRect(bin, i, 'Bin')),
    areas: listOf(layout.areas).map((area, i) => readRect(area, i, 'Area')),
  };
}

export function readPage(raw) {
  return {
    total: num(raw, 'total') ?? (Array.isArray(raw?.rows) ? raw.rows.length : 0),
    rows: Array.isArray(raw?.rows) ? raw.rows : Array.isArray(raw) ? raw : [],
  };
}

export function readStats(raw) {
  const histogram = listOf(raw?.histogram).map((bin) => ({
    from_mm: num(bin, 'from_mm', 'min_mm', 'lo_mm', 'start_mm', 'bin_mm') ?? 0,
    to_mm: num(bin, 'to_mm', 'max_mm', 'hi_mm', 'end_mm'),
    count: num(bin, 'count', 'n') ?? 0,
  }));
  // Counts per class come from `classes[]`; the server's `counts` mixes classes with outcomes
  // (placed, dropped, flagged), so only its total is taken from there.
  const classes = Array.isArray(raw?.classes) ? raw.classes : [];
  const counts = classes.length
    ? Object.fromEntries(classes.map((entry) => [text(entry, 'class', 'name') ?? '—', num(entry, 'count') ?? 0]))
    : raw?.counts && typeof raw.counts === 'object' ? { ...raw.counts } : {};
  const total = num(raw, 'counts.total', 'total');
  if (classes.length && total !== null) counts.total = total;
  return {
    counts,
    histogram,
    mean_mm: num(raw, 'mean_mm'),
    stddev_mm: num(raw, 'stddev_mm'),
    throughput_per_min: num(raw, 'throughput_per_min'),
  };
}

export function readObject(raw) {
  return {
    id: raw?.id ?? null,
    time: raw?.time ?? raw?.t ?? raw?.sorted_at ?? raw?.created_at ?? raw?.placed_at ?? null,
    job: raw?.job_id ?? raw?.job ?? null,
    mode: num(raw, 'mode'),
    class: text(raw, 'class', 'klass', 'category') ?? '—',
    height_mm: num(raw, 'height_mm'),
    distance_mm: num(raw, 'distance_mm'),
    destination: text(raw, 'destination', 'bin', 'area') ?? '—',
    cycle_ms: num(raw, 'cycle_ms', 'cycle_time_ms'),
    outcome: text(raw, 'outcome', 'result') ?? '—',
  };
}
