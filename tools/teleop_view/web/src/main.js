// The page of teleop-view: both arms drawn from the D-H rows GET /robots serves, moved by the
// frames the server pushes over /ws (live or replayed), with the EE paths, the constraint sphere,
// the status panel and a strip chart of the tracking errors. window.teleopView exposes the state
// for tests (tests/viewer/).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { forwardKinematics, originOf } from './fk.js';
import { ArmModel } from './arm_model.js';
import { PathLine } from './path_line.js';
import { StripChart } from './strip_chart.js';

const $ = (id) => document.getElementById(id);
const problems = [];

// The per-run token: teleop-view bound beyond 127.0.0.1 prints the page's URL with ?token=...
// and refuses every request without it; the page passes it on to each request it makes (its own
// files come with the cookie the server set on the first one).
const token = new URLSearchParams(window.location.search).get('token');
const withToken = (path) => (token ? `${path}?token=${encodeURIComponent(token)}` : path);

function showProblem(text) {
  problems.push(text);
  const box = $('problems');
  box.hidden = false;
  box.textContent = problems.join('\n');
}

window.addEventListener('error', (e) => showProblem(`page error: ${e.message}`));

// Side by side: the master base stands this far along +y of the slave base (the index rotation still
// applies). Overlaid: the master base is placed so its EE at the first frame is at the slave's EE.
const SIDE_BY_SIDE_OFFSET = new THREE.Vector3(0, 1.6, 0);
// Force feedback's arrows (docs/bilateral.md): the slave's contact force at its EE, the force for
// the operator at the master's EE, drawn from FORCE_MIN_N on, their length proportional.
const SLAVE_ARROW_M_PER_N = 0.001;   // 100 N: 10 cm
const MASTER_ARROW_M_PER_N = 0.01;   // 10 N: 10 cm
const ARROW_MAX_M = 0.5;
const FORCE_MIN_N = 0.05;
const RECONNECT_FIRST_MS = 500;
const RECONNECT_MAX_MS = 5000;

class Viewer {
  constructor(scene, session, replay) {
    this.sceneInfo = scene;
    this.session = session;
    this.replay = replay;
    this.mode = session.mode;
    this.frame = null;
    this.framesReceived = 0;
    this.connected = false;
    this.reconnects = 0;  // sockets opened after the first
    this.retryDelayMs = 0;
    // When the start-up steps happened [ms since navigation]: a test whose page is slow to come up
    // reads where the time went (the first render compiles every shader, on the CPU under SwiftShader).
    this.timing = { viewer_created: Math.round(performance.now()) };

    const view = $('view');
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setSize(view.clientWidth, view.clientHeight);
    view.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x1d2026);
    this.camera = new THREE.PerspectiveCamera(45, view.clientWidth / view.clientHeight, 0.01, 100);
    this.camera.up.set(0, 0, 1);  // robot frames: z up
    this.camera.position.set(2.2, -3.2, 2.0);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0.8, 0.8, 0.3);
    this.controls.update();
    // Render only when something changed (a frame, the camera): an idle page costs no CPU, and a
    // page in a test on a loaded machine takes none from the stations.
    this.needsRender = true;
    this.controls.addEventListener('change', () => { this.needsRender = true; });
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x333344, 1.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(3, -2, 5);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(6, 30, 0x556, 0x334);
    grid.rotation.x = Math.PI / 2;  // the xy plane
    this.scene.add(grid);
    this.scene.add(new THREE.AxesHelper(0.3));

    // The slave base frame is the world frame; the master hangs in its own group.
    this.masterGroup = new THREE.Group();
    this.masterGroup.matrixAutoUpdate = false;
    this.scene.add(this.masterGroup);
    this.masterGroup.add(new THREE.AxesHelper(0.3));
    this.master = new ArmModel(scene.master.dh, 0x4a90d9);
    this.slave = new ArmModel(scene.slave.dh, 0xd98a4a);
    this.masterGroup.add(this.master.group);
    this.scene.add(this.slave.group);
    const R = scene.slave_base_R_master_base;
    this.indexRotation = new THREE.Matrix4().set(
      R[0][0], R[0][1], R[0][2], 0, R[1][0], R[1][1], R[1][2], 0, R[2][0], R[2][1], R[2][2], 0, 0, 0, 0, 1);

    this.paths = {
      master_actual: new PathLine(0x7fc4ff, this.masterGroup),
      master_desired: new PathLine(0xffffff, this.masterGroup, true),
      slave_commanded: new PathLine(0xffe066, this.scene, true),
      slave_actual: new PathLine(0xff8c42, this.scene),
    };
    $('legend').innerHTML = '<span style="color:#fff">-- master desired</span><span style="color:#7fc4ff">master actual</span>' +
      '<span style="color:#ffe066">-- slave commanded</span><span style="color:#ff8c42">slave actual</span>';

    this.spheres = (scene.spheres || []).map((s) => {
      const mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 32, 16),
        new THREE.MeshBasicMaterial({ color: 0x888888, wireframe: true, transparent: true, opacity: 0.5 }));
      mesh.position.set(s.centre[0], s.centre[1], s.centre[2]);
      this.masterGroup.add(mesh);  // both spheres live in the WAM base frame
      return { info: s, mesh, active: false };
    });

    const arrow = (colour, parent) => {
      const a = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1, colour);
      a.visible = false;
      parent.add(a);
      return a;
    };
    this.forceArrows = { slave: arrow(0xff4040, this.scene), master: arrow(0x40ff80, this.masterGroup) };
    this.arrowLengths = { slave: 0, master: 0 };

    this.chart = new StripChart($('chart'));
    this.layout = 'side';
    this.follow = 'none';
    this.anchor = null;  // first master and slave EE seen, for the overlay
    this.placeMaster();

    if (this.mode === 'replay') this.loadReplay();
    this.bindControls();
    window.addEventListener('resize', () => { this.resize(); this.needsRender = true; });
    this.connect();
    this.renderer.setAnimationLoop(() => this.render());
  }

  resize() {
    const view = $('view');
    this.camera.aspect = view.clientWidth / view.clientHeight;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(view.clientWidth, view.clientHeight);
  }

  placeMaster() {
    const world_T_master = new THREE.Matrix4();
    if (this.layout === 'overlay' && this.anchor) {
      // T = Trans(p_slave - R p_master) R: the master's EE at the anchor coincides with the slave's.
      const p = new THREE.Vector3(...this.anchor.master).applyMatrix4(this.indexRotation);
      const offset = new THREE.Vector3(...this.anchor.slave).sub(p);
      world_T_master.makeTranslation(offset.x, offset.y, offset.z).multiply(this.indexRotation);
    } else {
      world_T_master.makeTranslation(SIDE_BY_SIDE_OFFSET.x, SIDE_BY_SIDE_OFFSET.y, SIDE_BY_SIDE_OFFSET.z)
        .multiply(this.indexRotation);
    }
    this.masterGroup.matrix.copy(world_T_master);
    this.masterGroup.matrixWorldNeedsUpdate = true;
  }

  loadReplay() {
    $('replay-controls').hidden = false;
    const r = this.replay;
    $('slider').max = String(r.duration);
    // The actual EE paths from the recorded joints through the page's own FK.
    const ee = (dh, rows) => rows.map((row) => {
      const frames = forwardKinematics(dh, row.slice(1));
      return [row[0], ...originOf(frames[frames.length - 1])];
    });
    this.paths.master_actual.setAll(ee(this.sceneInfo.master.dh, r.joints.master));
    this.paths.slave_actual.setAll(ee(this.sceneInfo.slave.dh, r.joints.slave));
    this.paths.master_desired.setAll(r.paths.master_desired);
    this.paths.slave_commanded.setAll(r.paths.slave_commanded);
    const m0 = r.joints.master[0], s0 = r.joints.slave[0];
    if (m0 && s0) this.setAnchor(m0.slice(1), s0.slice(1));
  }

  setAnchor(qm, qs) {
    const fm = forwardKinematics(this.sceneInfo.master.dh, qm);
    const fs = forwardKinematics(this.sceneInfo.slave.dh, qs);
    this.anchor = { master: originOf(fm[fm.length - 1]), slave: originOf(fs[fs.length - 1]) };
    this.placeMaster();
  }

  bindControls() {
    $('play').onclick = () => this.send({ cmd: this.frame && this.frame.playing ? 'pause' : 'play' });
    $('speed').onchange = (e) => this.send({ cmd: 'speed', value: Number(e.target.value) });
    $('slider').oninput = (e) => this.send({ cmd: 'seek', value: Number(e.target.value) });
    $('layout').onchange = (e) => { this.layout = e.target.value; this.placeMaster(); this.needsRender = true; };
    $('follow').onchange = (e) => { this.follow = e.target.value; };
  }

  // The page keeps its socket: when it closes (teleop-view restarted, or it closed a client whose
  // browser was too busy to answer a ping within --client-timeout-s) the page connects again, after
  // 0.5 s, doubling to at most 5 s; the next frame brings it back to the replay clock or live run.
  connect() {
    const ws = new WebSocket(`ws://${window.location.host}${withToken('/ws')}`);
    this.ws = ws;
    ws.onopen = () => {
      this.connected = true;
      this.retryDelayMs = 0;
      if (this.timing.socket_open) ++this.reconnects;
      this.timing.socket_open = this.timing.socket_open || Math.round(performance.now());
      $('connection').textContent = this.reconnects ? `connected (reconnected ${this.reconnects}x)` : 'connected';
    };
    ws.onclose = () => {
      this.connected = false;
      this.retryDelayMs = Math.min(RECONNECT_MAX_MS, this.retryDelayMs ? 2 * this.retryDelayMs : RECONNECT_FIRST_MS);
      $('connection').textContent =
        `disconnected (teleop-view stopped?); trying again in ${(this.retryDelayMs / 1000).toFixed(1)} s`;
      setTimeout(() => this.connect(), this.retryDelayMs);
    };
    ws.onmessage = (event) => {
      const message = JSON.parse(event.data);
      if (message.type === 'frame') this.onFrame(message);
    };
  }

  send(message) {
    if (this.ws && this.ws.readyState === WebSocket.OPEN) this.ws.send(JSON.stringify(message));
  }

  onFrame(f) {
    if (!this.frame) this.timing.first_frame = Math.round(performance.now());
    // A paused replay keeps sending the same moment: nothing to draw again (a page rendering on
    // the CPU would spend its whole time on it, and answer nothing else).
    const same = this.frame && f.mode === 'replay' && this.frame.t === f.t && this.frame.playing === f.playing &&
      this.frame.speed === f.speed;
    this.frame = f;
    ++this.framesReceived;
    if (same) return;
    this.needsRender = true;
    if (f.master) this.masterFk = forwardKinematics(this.sceneInfo.master.dh, f.master.q);
    if (f.slave) this.slaveFk = forwardKinematics(this.sceneInfo.slave.dh, f.slave.q);
    if (this.masterFk) this.master.update(this.masterFk);
    if (this.slaveFk) this.slave.update(this.slaveFk);
    if (this.mode === 'live') {
      if (!this.anchor && f.master && f.slave) this.setAnchor(f.master.q, f.slave.q);
      if (this.masterFk) this.paths.master_actual.append(f.t, originOf(this.masterFk[this.masterFk.length - 1]));
      if (this.slaveFk) this.paths.slave_actual.append(f.t, originOf(this.slaveFk[this.slaveFk.length - 1]));
      if (f.command && f.command.engaged) this.paths.slave_commanded.append(f.t, f.command.p);
    } else {
      for (const path of Object.values(this.paths)) path.showUntil(f.t);
      $('slider').value = String(f.t);
      $('time').textContent = `${f.t.toFixed(2)} / ${f.duration.toFixed(2)} s`;
      $('play').textContent = f.playing ? 'pause' : 'play';
    }
    this.updateSpheres(f);
    this.updateForces(f);
    this.updatePanel(f);
    this.chart.add(f.t, Object.fromEntries(Object.entries(f.stations).map(([n, s]) => [n, s.tracking_error_m])));
  }

  updateSpheres(f) {
    for (const s of this.spheres) {
      let active = false;
      if (f.desired && f.desired.active_constraint) {
        // Replay of the sim master: its own record of the active constraint.
        active = f.desired.active_constraint === (s.info.kind === 'jvlc' ? 'joint_volume' : 'obstacle');
      } else if (this.masterFk) {
        // Live: from the geometry, with the constraint's release margin.
        const c = new THREE.Vector3(...s.info.centre);
        if (s.info.kind === 'jvlc') {
          const p = new THREE.Vector3(...originOf(this.masterFk[s.info.frame]));
          active = p.distanceTo(c) >= s.info.radius - s.info.release_margin;
        } else {
          const line = new THREE.Vector3(...originOf(this.masterFk[s.info.line_frame]));
          const p = line.normalize().multiplyScalar(s.info.point_distance);
          active = p.distanceTo(c) <= s.info.radius + s.info.release_margin;
        }
      }
      s.active = active;
      s.mesh.material.color.set(active ? 0xff3b3b : 0x888888);
      s.mesh.material.opacity = active ? 0.8 : 0.4;
    }
  }

  updateForces(f) {
    const place = (side, sample, fk, metresPerNewton) => {
      const a = this.forceArrows[side];
      const v = sample ? new THREE.Vector3(...sample.force) : new THREE.Vector3();
      const n = v.length();
      a.visible = Boolean(fk) && Number.isFinite(n) && n >= FORCE_MIN_N;
      this.arrowLengths[side] = a.visible ? Math.min(ARROW_MAX_M, n * metresPerNewton) : 0;
      if (!a.visible) return;
      a.position.set(...originOf(fk[fk.length - 1]));
      a.setDirection(v.normalize());
      a.setLength(this.arrowLengths[side]);
    };
    place('slave', f.slave_wrench, this.slaveFk, SLAVE_ARROW_M_PER_N);
    place('master', f.master_force, this.masterFk, MASTER_ARROW_M_PER_N);
  }

  updatePanel(f) {
    $('mode').textContent = f.mode === 'replay' ? `replay ${this.session.replay_dir}` : 'live';
    const rows = Object.entries(f.stations).sort(([a], [b]) => a.localeCompare(b)).map(([name, s]) => {
      const latency = s.source_latency_last_ns ? (s.source_latency_last_ns * 1e-6).toFixed(2) : '-';
      return `<tr data-station="${escapeHtml(name)}"><td>${escapeHtml(name)}</td>` +
        `<td class="state state-${escapeHtml(s.state)}">${escapeHtml(s.state)}</td>` +
        `<td>${escapeHtml(s.solver_status)}</td><td>${fmt(s.min_singular_value, 4)}</td>` +
        `<td>${fmt(s.tracking_error_m * 1e3, 2)}</td><td>${latency}</td>` +
        `<td>${s.received} / ${s.rejected} / ${s.stale} / ${s.dropped}</td></tr>`;
    });
    $('stations').querySelector('tbody').innerHTML = rows.join('');
    // A station of an open deployment (no DDS Security) says so in its Status: anyone who can
    // reach its transport can read and command it.
    const unsecured = unsecuredStations(f);
    $('security').textContent = unsecured.length
      ? `UNSECURED: ${unsecured.join(', ')} ${unsecured.length > 1 ? 'run' : 'runs'} without DDS Security` : '';
    $('security').className = unsecured.length ? 'unsecured' : '';
    // Live: a station the viewer expects and has not heard for a while (teleop-view words it).
    const silent = f.silent || [];
    $('silence').innerHTML = silent.map((s) => `<div data-station="${escapeHtml(s.station)}">${escapeHtml(s.text)}` +
      `${f.rejoins ? ` · rejoined ${f.rejoins}x` : ''}</div>`).join('');
    const e2e = f.e2e_ns == null ? '-' : `${(f.e2e_ns * 1e-6).toFixed(2)} ms`;
    const norm = (s) => (s ? Math.hypot(...s.force).toFixed(1) : null);
    const forces = f.slave_wrench || f.master_force
      ? ` · force: slave contact ${norm(f.slave_wrench) ?? '-'} N, operator ${norm(f.master_force) ?? '-'} N` : '';
    $('streams').textContent = `e2e latency ${e2e} · samples lost: master ${f.lost.master}, ` +
      `slave ${f.lost.slave}, commands ${f.lost.command}${forces}`;
  }

  render() {
    if (!this.needsRender) return;
    this.needsRender = false;
    if (this.follow !== 'none') {
      const fk = this.follow === 'master' ? this.masterFk : this.slaveFk;
      if (fk) {
        const p = new THREE.Vector3(...originOf(fk[fk.length - 1]));
        if (this.follow === 'master') p.applyMatrix4(this.masterGroup.matrix);
        const shift = p.clone().sub(this.controls.target);
        this.controls.target.copy(p);
        this.camera.position.add(shift);
      }
    }
    this.controls.update();  // may raise 'change' (damping): renders once more, then rests
    const started = performance.now();
    this.renderer.render(this.scene, this.camera);
    if (!this.timing.first_render) {
      this.timing.first_render = { at: Math.round(started), took: Math.round(performance.now() - started) };
    }
  }

  /** What tests read: the frame's time, joints, EE positions (each arm's base frame), states. */
  state() {
    const f = this.frame;
    const arm = (sample, fk) => sample && fk ? {
      seq: sample.seq, t_ns: sample.t_ns, source_t_ns: sample.source_t_ns, q: sample.q.slice(),
      ee: originOf(fk[fk.length - 1]),
    } : null;
    return {
      mode: this.mode,
      connected: this.connected,
      reconnects: this.reconnects,
      framesReceived: this.framesReceived,
      t: f ? f.t : null,
      playing: f ? f.playing : null,
      frame_mono_ns: f ? f.frame_mono_ns : null,
      master: f ? arm(f.master, this.masterFk) : null,
      slave: f ? arm(f.slave, this.slaveFk) : null,
      command: f ? f.command : null,
      stations: f ? Object.fromEntries(Object.entries(f.stations).map(([n, s]) => [n, s.state])) : {},
      unsecured: f ? unsecuredStations(f) : [],
      silence: [...document.querySelectorAll('#silence div')].map((d) => d.textContent),
      silent: f && f.silent ? f.silent.map((s) => ({ station: s.station, all: s.all, for_s: s.for_s })) : [],
      rejoins: f ? f.rejoins || 0 : 0,
      spheres: this.spheres.map((s) => ({ kind: s.info.kind, active: s.active })),
      forces: {
        slave: f && f.slave_wrench ? f.slave_wrench.force.slice() : null,
        master: f && f.master_force ? f.master_force.force.slice() : null,
      },
      arrows: Object.fromEntries(Object.entries(this.forceArrows).map(([side, a]) => [side, {
        visible: a.visible, length: this.arrowLengths[side],
        origin: a.visible ? [a.position.x, a.position.y, a.position.z] : null,
      }])),
      lost: f ? f.lost : null,
      problems: problems.slice(),
      timing: { ...this.timing },
    };
  }
}

/** Names of the stations whose last Status says they run without DDS Security, sorted. */
function unsecuredStations(f) {
  return Object.entries(f.stations).filter(([, s]) => s.secured === false).map(([n]) => n).sort();
}

function fmt(x, digits) {
  return typeof x === 'number' && Number.isFinite(x) ? x.toFixed(digits) : '-';
}

function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}

async function getJson(path) {
  const response = await fetch(withToken(path));
  if (!response.ok) throw new Error(`GET ${path}: HTTP ${response.status}`);
  return response.json();
}

let viewer = null;
window.teleopView = {
  ready: false,
  state: () => (viewer ? viewer.state() : { problems: problems.slice(), framesReceived: 0 }),
  play: () => viewer && viewer.send({ cmd: 'play' }),
  pause: () => viewer && viewer.send({ cmd: 'pause' }),
  seek: (t) => viewer && viewer.send({ cmd: 'seek', value: t }),
  setSpeed: (s) => viewer && viewer.send({ cmd: 'speed', value: s }),
};

(async () => {
  try {
    const [scene, session] = await Promise.all([getJson('/robots'), getJson('/session')]);
    for (const p of session.problems) showProblem(p);
    const replay = session.mode === 'replay' ? await getJson('/replay') : null;
    viewer = new Viewer(scene, session, replay);
    window.teleopView.ready = true;
  } catch (e) {
    showProblem(`cannot start the view: ${e.message}`);
  }
})();
