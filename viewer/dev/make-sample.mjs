// Writes a synthetic run in the triflock-report/1 format (docs/report-data.md), for developing
// the viewer before a real `triflock run` exists and for size/speed checks at 1,000 UAVs.
//   node dev/make-sample.mjs OUT.json [UAVS=5] [FRAMES=600] [NAME]
import { writeFileSync } from 'node:fs';

const [out = 'dev/sample.json', uavArg = '5', frameArg = '600', nameArg] = process.argv.slice(2);
const N = Number(uavArg);
const F = Number(frameArg);
const name = nameArg ?? `synthetic-${N}`;

const modes = ['cruise', 'avoid_easy', 'avoid_medium', 'avoid_hard', 'wait', 'boost', 'layered', 'done'];
const directions = ['front', 'back', 'left', 'right', 'top', 'bottom'];
const spacing = 1.0;
const half = Math.PI / 6;
const speed = 0.5;
const dt = 0.02;
const goalX = 12;

// triangular lattice: row r holds r + 1 UAVs; (r, j) follows (r - 1, min(j, r - 1))
const slots = [];
const uavs = [];
for (let r = 0, id = 0; id < N; ++r) {
  for (let j = 0; j <= r && id < N; ++j, ++id) {
    slots.push([-r * spacing * Math.cos(half), (r / 2 - j) * 2 * spacing * Math.sin(half)]);
    const leader = r === 0 ? -1 : (r * (r - 1)) / 2 + Math.min(j, r - 1);
    uavs.push({ id, leader, role: 'follower' });
  }
}
const followerCount = new Array(N).fill(0);
for (const u of uavs) if (u.leader >= 0) followerCount[u.leader]++;
for (const u of uavs) {
  if (u.leader < 0) u.role = 'leader';
  else if (followerCount[u.id] > 0) u.role = 'both';
}
const width = Math.max(4, -Math.min(...slots.map((s) => s[0])) + 2);
const halfY = Math.max(4, Math.max(...slots.map((s) => Math.abs(s[1]))) + 1);
const arena = { min: [-width, -halfY, 0], max: [goalX + 2, halfY, 3] };
const obstacles = [
  [4, -1, 0, 5, 1, 1.6],
  [8, -3, 0, 8.1, -0.5, 2],
  [8, 0.5, 0, 8.1, 3, 2],
  [11.4, -0.4, 0.7, 12.6, 0.4, 0.75],
];

const totalTime = (goalX + width) / speed;
const stride = Math.max(1, Math.round(totalTime / dt / F));
const t = [];
const positions = new Float32Array(F * N * 3);
const modeBytes = new Uint8Array(F * N);
const sensorBytes = new Uint8Array(F * N);
const linkedBytes = new Uint8Array(F * N);
const minSep = [];
const formErr = [];
const msgs = [];
const events = [];
const lastMode = new Int8Array(N).fill(-1);
let rng = 12345;
const rand = () => ((rng = (rng * 1103515245 + 12345) >>> 0) / 4294967296);

for (let f = 0; f < F; ++f) {
  const time = f * stride * dt;
  t.push(Number(time.toFixed(4)));
  const lx = Math.min(goalX, time * speed);
  const dissolved = lx >= goalX;
  let err2 = 0;
  for (let i = 0; i < N; ++i) {
    const lag = i === 0 ? 0 : 0.15 * Math.sin(time * 0.7 + i);
    let x = lx + slots[i][0] - lag;
    let y = slots[i][1] + (i === 0 ? 0 : 0.05 * Math.sin(time * 1.3 + i * 0.5));
    const over = Math.exp(-((x - 4.5) ** 2) / 0.8);
    let z = 1.2 + 0.7 * over;
    if (dissolved && i === 0) z = 1.2 - Math.min(0.9, (time - goalX / speed) * 0.2);
    x = Math.max(arena.min[0] + 0.2, x);
    const k = (f * N + i) * 3;
    positions[k] = x;
    positions[k + 1] = y;
    positions[k + 2] = z;
    let mode = 0;
    if (dissolved) mode = 7;
    else if (over > 0.3) mode = 2;
    else if (Math.abs(x - 8) < 0.4) mode = 6;
    else if (lag > 0.12) mode = 5;
    else if (lag < -0.12) mode = 4;
    modeBytes[f * N + i] = mode;
    let bits = 0;
    if (over > 0.3) bits |= 1;
    if (Math.abs(x - 8) < 0.4) bits |= 4 | 8;
    if (rand() < 0.01) bits |= 1 << Math.floor(rand() * 6);
    sensorBytes[f * N + i] = bits;
    linkedBytes[f * N + i] = i > 0 && !dissolved ? 1 : 0;
    if (i > 0) err2 += lag * lag;
    if (mode !== lastMode[i] && events.length < 5000) {
      events.push({ t: t[f], uav: i, type: 'mode', mode: modes[mode] });
      lastMode[i] = mode;
    }
  }
  minSep.push(N > 1 ? Number((spacing - 0.1 * Math.abs(Math.sin(time))).toFixed(4)) : null);
  formErr.push(N > 1 ? Number(Math.sqrt(err2 / (N - 1)).toFixed(4)) : 0);
  msgs.push(dissolved ? 0 : Number((N - 1) * 5 * (0.8 + 0.2 * Math.sin(time))).toFixed(2) * 1);
}
events.push({ t: Number((goalX / speed).toFixed(3)), uav: 0, type: 'goal_reached' });
events.sort((a, b) => a.t - b.t);
events.length = Math.min(events.length, 5000);

const b64 = (a) => Buffer.from(a.buffer, a.byteOffset, a.byteLength).toString('base64');
const data = {
  format: 'triflock-report/1',
  name,
  arena,
  obstacles,
  uav_radius: 0.1,
  sensors: { range: 0.5, fov_deg: 45 },
  dt,
  uavs,
  modes,
  directions,
  frames: {
    count: F,
    stride,
    t,
    positions: b64(positions),
    modes: b64(modeBytes),
    sensors: b64(sensorBytes),
    linked: b64(linkedBytes),
  },
  series: { min_separation_m: minSep, formation_error_m: formErr, messages_per_s: msgs },
  metrics: {
    success: true,
    uav_count: N,
    steps: F * stride,
    sim_time_s: t[F - 1],
    time_to_goal_s: goalX / speed,
    completion_time_s: t[F - 1],
    collisions: { uav_obstacle: 0, uav_uav: 0 },
    min_separation_m: 0.9,
    min_clearance_m: 0.21,
    path_length_m: { mean: 12.4, max: 13.1 },
    formation_error_m: { rms: 0.1, max: 0.15 },
    messages: { sent: 1234, delivered: 1234, bytes: 1234 * 14 },
    follower_wait_s: { mean: 0.4, max: 1.2 },
    wall_time_s: 0.05,
  },
  events,
};
writeFileSync(out, JSON.stringify(data));
console.log(`${out}: ${N} UAVs x ${F} frames, ${(JSON.stringify(data).length / 1e6).toFixed(2)} MB`);
