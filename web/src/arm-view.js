// The 3D arm (three.js): the D-H chain from /api/arm/model drawn as links and joints on the
// table with its sorting area, bins and areas and the keep-out zones, following the live joint
// angles, with a marker where a Cartesian target is and a checked program's path, its arm playing
// through the steps. It renders only when something changes (or a program plays), to spare the CPU.
import {
  WebGLRenderer, Scene, PerspectiveCamera, Object3D, Mesh, Group, Color, Vector3,
  AmbientLight, DirectionalLight, MeshStandardMaterial, MeshBasicMaterial, LineBasicMaterial,
  CylinderGeometry, SphereGeometry, BoxGeometry, PlaneGeometry, CircleGeometry, EdgesGeometry,
  LineSegments, BufferGeometry, Line, GridHelper, LatheGeometry, Vector2, DoubleSide,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { $, el, fmt } from './dom.js';
import * as store from './store.js';
import { JOINTS, readArmModel, readWorkspace } from './contract.js';
import { chainFromModel } from './arm-kinematics.js';
import * as api from './api-client.js';
import { showError } from './notices.js';

const DEG = Math.PI / 180;
const LINK_RADIUS_MM = 9;
const COLOURS = { link: 0x3d7bd9, joint: 0xe8e8e8, table: 0x2a3038, sorting: 0x8a6d3b, bin: 0x5aa06a, area: 0x7a5ab0, reachable: 0x3fbf5f, unreachable: 0xe04848, pending: 0xe0b040, reference: 0xf0a020, keepOut: 0xe04848, workspace: 0x3fbf9f, program: 0x40c8e8 };
// A checked program plays in its own time, slowed down to be seen when shorter than this, and
// sped up when longer than that.
const SHORTEST_PLAY_S = 3;
const LONGEST_PLAY_S = 10;

let renderer; let scene; let camera; let controls;
let armRoot = null;
let jointFrames = [];
let chain = null;
let fingers = [];
let tableGroup = null;
let targetMarker = null;
let ghost = null;  // the reference pose's arm, drawn see-through
let zoneGroup = null;
let envelope = null;  // the workspace's envelope, revolved over the base's range
let programGhost = null;  // a checked program's arm, played through its steps
let programPath = null;
let playback = null;  // the play in progress: a newer one ends it
let renderQueued = false;

function requestRender() {
  if (renderQueued || !renderer) return;
  renderQueued = true;
  requestAnimationFrame(() => {
    renderQueued = false;
    renderer.render(scene, camera);
  });
}

// A cylinder from `from` to `to` in the parent's frame (cylinders are built along +y).
function segment(from, to, radius, material) {
  const direction = new Vector3().subVectors(to, from);
  const length = direction.length();
  const mesh = new Mesh(new CylinderGeometry(radius, radius, Math.max(length, 0.01), 16), material);
  mesh.position.copy(from).addScaledVector(direction, 0.5);
  if (length > 0) mesh.quaternion.setFromUnitVectors(new Vector3(0, 1, 0), direction.normalize());
  return mesh;
}

// The chain's links and joints in `materials`: the live arm, or the ghost of a reference pose.
function armFigure(materials) {
  const root = new Group();
  const frames = [];
  let parent = root;
  for (const row of chain.rows) {
    const jointFrame = new Object3D();
    jointFrame.add(new Mesh(new SphereGeometry(LINK_RADIUS_MM * 1.5, 16, 12), materials.joint));
    const corner = new Vector3(0, 0, row.d_mm);
    const end = new Vector3(row.a_mm, 0, row.d_mm);
    if (row.d_mm) jointFrame.add(segment(new Vector3(), corner, LINK_RADIUS_MM, materials.link));
    if (row.a_mm) jointFrame.add(segment(corner, end, LINK_RADIUS_MM, materials.link));
    const next = new Object3D();
    next.position.copy(end);
    next.rotation.x = row.alpha_deg * DEG;
    jointFrame.add(next);
    parent.add(jointFrame);
    frames.push({ frame: jointFrame, offset: row.theta_offset_deg * DEG });
    parent = next;
  }
  const gripper = buildGripper(materials);
  parent.add(gripper.group);
  return { root, frames, fingers: gripper.fingers };
}

function buildArm() {
  if (armRoot) scene.remove(armRoot);
  if (ghost) scene.remove(ghost.root);
  if (programGhost) scene.remove(programGhost.root);
  const figure = armFigure({
    link: new MeshStandardMaterial({ color: COLOURS.link, metalness: 0.2, roughness: 0.6 }),
    joint: new MeshStandardMaterial({ color: COLOURS.joint, roughness: 0.5 }),
    finger: new MeshStandardMaterial({ color: 0xd0d0d0 }),
  });
  armRoot = figure.root;
  armRoot.add(segment(new Vector3(0, 0, 0), new Vector3(0, 0, 8), 45, new MeshStandardMaterial({ color: 0x444c56 })));
  jointFrames = figure.frames;
  fingers = figure.fingers;
  scene.add(armRoot);
  const see = (color) => new MeshBasicMaterial({ color, transparent: true, opacity: 0.35, depthWrite: false });
  ghost = armFigure({ link: see(COLOURS.reference), joint: see(COLOURS.reference), finger: see(COLOURS.reference) });
  scene.add(ghost.root);
  const program = see(COLOURS.program);
  programGhost = armFigure({ link: program, joint: program, finger: program });
  scene.add(programGhost.root);
  showReference();
  showProgramPreview();
}

function buildGripper(materials) {
  const group = new Group();
  if (chain.tool_mm) group.add(segment(new Vector3(), new Vector3(0, 0, chain.tool_mm), LINK_RADIUS_MM * 0.8, materials.link));
  const pair = [-1, 1].map((side) => {
    const finger = new Mesh(new BoxGeometry(4, 14, 30), materials.finger);
    finger.userData.side = side;
    finger.position.set(side * 15, 0, chain.tool_mm - 15);
    group.add(finger);
    return finger;
  });
  return { group, fingers: pair };
}

function setAngles(frames, anglesDeg) {
  frames.forEach(({ frame, offset }, i) => {
    frame.rotation.z = offset + (anglesDeg[i] ?? 0) * DEG;
  });
}

function setOpening(pair, openingMm) {
  for (const finger of pair) finger.position.x = finger.userData.side * (openingMm / 2 + 2);
}

// The pose at `t` s into the program, interpolated between the frames around it.
function poseAt(frames, t) {
  const next = frames.findIndex((frame) => frame.t_s > t);
  if (next === -1) return frames.at(-1);
  if (next === 0) return frames[0];
  const [a, b] = [frames[next - 1], frames[next]];
  const k = (t - a.t_s) / (b.t_s - a.t_s);
  const gripper = a.gripper_mm === null || b.gripper_mm === null ? b.gripper_mm : a.gripper_mm + (b.gripper_mm - a.gripper_mm) * k;
  return { angles: a.angles.map((angle, i) => angle + (b.angles[i] - angle) * k), gripper_mm: gripper };
}

function playFrame(play, now) {
  if (playback !== play) return;
  const t = ((now - play.startMs) / 1000) * play.speedUp;
  const pose = poseAt(play.frames, t);
  setAngles(programGhost.frames, pose.angles);
  if (pose.gripper_mm !== null) setOpening(programGhost.fingers, pose.gripper_mm);
  renderer.render(scene, camera);
  if (t < play.frames.at(-1).t_s) requestAnimationFrame((later) => playFrame(play, later));
}

// The checked program (store key programPreview: the grip point's path as [x, y, z] points and
// frames {t_s, angles, gripper_mm} in time order): the path as a line, and the see-through arm
// playing through the frames from the start each time the preview is set.
function showProgramPreview() {
  if (!scene || !programGhost) return;
  if (programPath) scene.remove(programPath);
  programPath = null;
  const preview = store.get('programPreview');
  if (preview?.points.length > 1) {
    programPath = new Line(new BufferGeometry().setFromPoints(preview.points.map((point) => new Vector3(...point))), new LineBasicMaterial({ color: COLOURS.program }));
    scene.add(programPath);
  }
  programGhost.root.visible = Boolean(preview?.frames.length);
  $('#arm-program').textContent = preview ? `cyan: the checked program, its grip point's path (${preview.points.length} points) and its arm playing the steps` : '';
  showLegend(store.get('model'));
  playback = null;
  if (!programGhost.root.visible) return requestRender();
  const total = preview.frames.at(-1).t_s;
  const playS = Math.min(Math.max(total, SHORTEST_PLAY_S), LONGEST_PLAY_S);
  const play = { frames: preview.frames, startMs: performance.now(), speedUp: total > 0 ? total / playS : 1 };
  playback = play;
  requestAnimationFrame((now) => playFrame(play, now));
}

// The reference pose the servo calibration asks the operator to match, or none.
function showReference() {
  const angles = store.get('referencePose');
  if (!ghost) return;
  ghost.root.visible = Array.isArray(angles);
  if (ghost.root.visible) setAngles(ghost.frames, angles);
  $('#arm-reference').textContent = ghost.root.visible ? 'amber: the reference pose to match' : '';
  requestRender();
}

function showJoints() {
  const byName = new Map((store.get('joints') ?? []).map((joint) => [joint.name, joint.angle_deg]));
  setAngles(jointFrames, JOINTS.slice(0, jointFrames.length).map((name) => byName.get(name) ?? 0));
  const opening = store.get('gripper')?.opening_mm;
  if (opening !== null && opening !== undefined) setOpening(fingers, opening);
  const pose = store.get('pose');
  $('#arm-pose').textContent = pose ? `grip point x ${fmt(pose.x_mm, 0)} · y ${fmt(pose.y_mm, 0)} · z ${fmt(pose.z_mm, 0)} mm · pitch ${fmt(pose.pitch_deg, 0)}°` : '';
  requestRender();
}

function flatShape(rect, colour, lift) {
  const geometry = rect.round ? new CircleGeometry(rect.width_mm / 2, 32) : new PlaneGeometry(rect.width_mm, rect.depth_mm);
  const mesh = new Mesh(geometry, new MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.55 }));
  mesh.position.set(rect.x_mm, rect.y_mm, rect.z_mm + lift);
  return mesh;
}

function binShape(rect) {
  const height = rect.height_mm || 40;
  const box = new BoxGeometry(rect.width_mm, rect.depth_mm, height);
  const group = new Group();
  group.add(new LineSegments(new EdgesGeometry(box), new LineBasicMaterial({ color: COLOURS.bin })));
  group.add(new Mesh(box, new MeshBasicMaterial({ color: COLOURS.bin, transparent: true, opacity: 0.18 })));
  group.position.set(rect.x_mm, rect.y_mm, rect.z_mm + height / 2);
  return group;
}

function buildTable(model) {
  if (tableGroup) scene.remove(tableGroup);
  tableGroup = new Group();
  const table = new Mesh(new PlaneGeometry(900, 900), new MeshStandardMaterial({ color: COLOURS.table }));
  table.position.set(150, 0, -0.5);
  tableGroup.add(table);
  const grid = new GridHelper(900, 18, 0x55606c, 0x3a424c);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(150, 0, 0);
  tableGroup.add(grid);
  if (model?.sortingArea) tableGroup.add(flatShape(model.sortingArea, COLOURS.sorting, 0.6));
  for (const area of model?.areas ?? []) tableGroup.add(flatShape(area, COLOURS.area, 0.4));
  for (const bin of model?.bins ?? []) tableGroup.add(binShape(bin));
  scene.add(tableGroup);
  showLegend(model);
}

function showLegend(model) {
  const swatch = (colour) => el('span', { class: 'swatch', style: `background:#${new Color(colour).getHexString()}` });
  const items = [];
  if (model?.sortingArea) items.push(el('li', {}, swatch(COLOURS.sorting), 'sorting area'));
  for (const bin of model?.bins ?? []) items.push(el('li', {}, swatch(COLOURS.bin), `bin: ${bin.name}`));
  for (const area of model?.areas ?? []) items.push(el('li', {}, swatch(COLOURS.area), `area: ${area.name}`));
  if (envelope?.visible) items.push(el('li', {}, swatch(COLOURS.workspace), 'workspace envelope'));
  if (programPath) items.push(el('li', {}, swatch(COLOURS.program), 'checked program: grip-point path and arm'));
  if (store.get('keepOut')?.zones.length) items.push(el('li', {}, swatch(COLOURS.keepOut), 'keep-out zone (solid: it refused the last move)'));
  items.push(el('li', {}, swatch(COLOURS.reachable), 'Cartesian target (red when unreachable)'));
  $('#arm-legend').replaceChildren(...items);
}

// Each zone a see-through red box with its edges; the one that refused the last move more solid.
function showZones() {
  if (!scene) return;
  if (zoneGroup) scene.remove(zoneGroup);
  zoneGroup = new Group();
  const refused = store.get('keepOutRefusal')?.zone;
  for (const zone of store.get('keepOut')?.zones ?? []) {
    const size = zone.max_mm.map((max, i) => max - zone.min_mm[i]);
    const box = new BoxGeometry(...size);
    const mark = new Group();
    mark.add(new LineSegments(new EdgesGeometry(box), new LineBasicMaterial({ color: COLOURS.keepOut })));
    mark.add(new Mesh(box, new MeshBasicMaterial({ color: COLOURS.keepOut, transparent: true, opacity: zone.name === refused ? 0.6 : 0.22, depthWrite: false })));
    mark.position.set(...zone.min_mm.map((min, i) => min + size[i] / 2));
    mark.name = `keep-out ${zone.name}`;
    zoneGroup.add(mark);
  }
  scene.add(zoneGroup);
  showLegend(store.get('model'));
  requestRender();
}

// Whether a point (mm) lies in the envelope: within the base's range, and between the radii the
// grip point reaches in its band of height.
function inWorkspace(point) {
  const workspace = store.get('workspace');
  const base = store.get('model')?.limits?.[0];
  if (!workspace || !base) return null;
  const angle = Math.atan2(point.y_mm ?? 0, point.x_mm) / DEG;
  if (angle < base.min_deg - 1e-6 || angle > base.max_deg + 1e-6) return false;
  const radius = Math.hypot(point.x_mm, point.y_mm ?? 0);
  return workspace.bands.some((band) => point.z_mm >= band.z_min_mm && point.z_mm <= band.z_max_mm && radius >= band.radius_min_mm && radius <= band.radius_max_mm);
}

// The envelope's profile (outer radii up, inner radii down) turned about the base axis over the
// base's range. The lathe turns about its y axis from -y towards +x once laid on the table.
function showWorkspace() {
  if (!scene) return;
  if (envelope) scene.remove(envelope);
  envelope = null;
  const workspace = store.get('workspace');
  const base = store.get('model')?.limits?.[0];
  if (workspace?.bands.length && base) {
    const bands = [...workspace.bands].sort((a, b) => a.z_min_mm - b.z_min_mm);
    const outer = bands.flatMap((band) => [new Vector2(band.radius_max_mm, band.z_min_mm), new Vector2(band.radius_max_mm, band.z_max_mm)]);
    const inner = [...bands].reverse().flatMap((band) => [new Vector2(band.radius_min_mm, band.z_max_mm), new Vector2(band.radius_min_mm, band.z_min_mm)]);
    const geometry = new LatheGeometry([...outer, ...inner, outer[0]], 48, base.min_deg * DEG + Math.PI / 2, (base.max_deg - base.min_deg) * DEG);
    envelope = new Mesh(geometry, new MeshBasicMaterial({ color: COLOURS.workspace, transparent: true, opacity: 0.08, side: DoubleSide, depthWrite: false }));
    envelope.rotation.x = Math.PI / 2;
    envelope.visible = store.get('showWorkspace') !== false;
    scene.add(envelope);
    $('#workspace-summary').textContent = `envelope: the grip point reaches ${fmt(workspace.max_radius_mm, 0, 'mm')} from the base axis, over ${fmt(base.min_deg, 0)}…${fmt(base.max_deg, 0)}° of base`;
  }
  showLegend(store.get('model'));
  requestRender();
}

function showTarget(target) {
  if (targetMarker) scene.remove(targetMarker);
  targetMarker = null;
  if (!target || target.x_mm === null || target.x_mm === undefined) return requestRender();
  const colour = target.reachable === null ? COLOURS.pending : target.reachable ? COLOURS.reachable : target.blockedBy ? COLOURS.keepOut : COLOURS.unreachable;
  targetMarker = new Group();
  targetMarker.add(new Mesh(new SphereGeometry(10, 16, 12), new MeshBasicMaterial({ color: colour })));
  const drop = new BufferGeometry().setFromPoints([new Vector3(0, 0, 0), new Vector3(0, 0, -(target.z_mm ?? 0))]);
  targetMarker.add(new Line(drop, new LineBasicMaterial({ color: colour })));
  targetMarker.position.set(target.x_mm, target.y_mm ?? 0, target.z_mm ?? 0);
  scene.add(targetMarker);
  const refusal = target.blockedBy ? ` — refused: keep-out zone “${target.blockedBy}”` : target.reachable === false ? ' — unreachable' : '';
  const inside = inWorkspace(target);
  const where = inside === null ? '' : inside ? ', inside the workspace' : ', outside the workspace';
  $('#arm-target').textContent = `target x ${fmt(target.x_mm, 0)} · y ${fmt(target.y_mm, 0)} · z ${fmt(target.z_mm, 0)} mm${where}${refusal}`;
  requestRender();
}

function hasWebGl() {
  const probe = document.createElement('canvas');
  return Boolean(probe.getContext('webgl2') || probe.getContext('webgl'));
}

function createScene(host) {
  renderer = new WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
  renderer.setSize(host.clientWidth, host.clientHeight);
  host.append(renderer.domElement);
  renderer.domElement.setAttribute('aria-label', '3D view of the arm; drag to orbit, scroll to zoom');
  scene = new Scene();
  scene.background = new Color(0x1b1f24);
  camera = new PerspectiveCamera(45, host.clientWidth / host.clientHeight, 5, 5000);
  camera.up.set(0, 0, 1);
  camera.position.set(650, -560, 480);
  scene.add(new AmbientLight(0xffffff, 0.7));
  const sun = new DirectionalLight(0xffffff, 1.6);
  sun.position.set(300, -400, 800);
  scene.add(sun);
  controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(150, 0, 100);
  controls.update();
  controls.addEventListener('change', requestRender);
  new ResizeObserver(() => {
    renderer.setSize(host.clientWidth, host.clientHeight);
    camera.aspect = host.clientWidth / Math.max(host.clientHeight, 1);
    camera.updateProjectionMatrix();
    requestRender();
  }).observe(host);
}

function applyModel(model) {
  chain = chainFromModel(model);
  buildArm();
  buildTable(model);
  showZones();
  showWorkspace();
  showJoints();
  showTarget(store.get('target'));
}

export async function loadArmModel() {
  try {
    store.set('model', readArmModel(await api.get('/api/arm/model')));
    store.set('workspace', readWorkspace(await api.get('/api/arm/workspace')));
  } catch (error) {
    if (error.status !== 0) showError('Load the arm model', error);
  }
}

export function mountArmView() {
  const host = $('#arm-view');
  if (!hasWebGl()) {
    host.append(el('p', { class: 'muted', text: 'The 3D view needs WebGL, which this browser does not offer. The joint table shows the same angles.' }));
    return;
  }
  createScene(host);
  applyModel(null);
  store.on('model', applyModel);
  for (const key of ['joints', 'gripper', 'pose']) store.on(key, showJoints);
  store.on('target', showTarget);
  store.on('referencePose', showReference);
  store.on('keepOut', showZones);
  store.on('workspace', showWorkspace);
  store.on('showWorkspace', () => {
    if (envelope) envelope.visible = store.get('showWorkspace');
    showLegend(store.get('model'));
    requestRender();
  });
  store.on('keepOutRefusal', showZones);
  store.on('programPreview', showProgramPreview);
}
