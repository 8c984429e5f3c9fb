// Reads and decodes the run data embedded in the page (docs/report-data.md, triflock-report/1).
// Decoding happens once, into typed arrays that the scene and charts share.

export const FORMAT = 'triflock-report/1';

export class DataError extends Error {}

function decodeBase64(text) {
  if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

// `where`: how an error names the object holding `key`
function bytesOf(frames, key, expected, where = 'frames') {
  const text = frames[key];
  if (typeof text !== 'string') throw new DataError(`${where}.${key} is missing`);
  const bytes = decodeBase64(text);
  if (bytes.length !== expected) {
    throw new DataError(`${where}.${key} holds ${bytes.length} bytes, expected ${expected}`);
  }
  return bytes;
}

function numbers(list, count, name) {
  const out = new Float64Array(count);
  for (let i = 0; i < count; ++i) {
    const v = list?.[i];
    out[i] = v === null || v === undefined || !Number.isFinite(Number(v)) ? NaN : Number(v);
  }
  if (list && list.length !== count) console.warn(`${name}: ${list.length} values for ${count} frames`);
  return out;
}

// Returns the raw JSON object, or null when the page is the bare template.
export function readEmbedded(doc = document) {
  const element = doc.getElementById('triflock-data');
  if (!element) throw new DataError('the page holds no run data element');
  const text = element.textContent.trim();
  // the bare template still holds its placeholder (spelled so it never appears twice in the bundle)
  if (/^_{2}TRIFLOCK_DATA_{2}$/.test(text)) return null;
  try {
    return JSON.parse(text);
  } catch (error) {
    throw new DataError(`the embedded run data is not valid JSON (${error.message})`);
  }
}

export function decodeRun(raw) {
  if (!raw || raw.format !== FORMAT) {
    throw new DataError(`unsupported report data format ${JSON.stringify(raw?.format)}, expected ${FORMAT}`);
  }
  const uavs = Array.isArray(raw.uavs) ? raw.uavs : [];
  const uavCount = uavs.length;
  const frames = raw.frames ?? {};
  const frameCount = Number(frames.count ?? 0);
  const cells = frameCount * uavCount;

  const posBytes = bytesOf(frames, 'positions', cells * 12);
  // a fresh decode starts at offset 0 of its own buffer, so the float view is aligned
  const positions = posBytes.byteOffset % 4 === 0
    ? new Float32Array(posBytes.buffer, posBytes.byteOffset, cells * 3)
    : new Float32Array(posBytes.slice().buffer);

  const roleNames = ['leader', 'follower', 'both'];
  const role = new Uint8Array(uavCount);
  const leader = new Int32Array(uavCount);
  uavs.forEach((u, i) => {
    const r = roleNames.indexOf(u.role);
    role[i] = r < 0 ? 1 : r;
    leader[i] = Number.isInteger(u.leader) ? u.leader : -1;
  });

  const series = raw.series ?? {};
  const arena = raw.arena ?? { min: [0, 0, 0], max: [1, 1, 1] };
  return {
    raw,
    name: typeof raw.name === 'string' ? raw.name : String(raw.name ?? ''),
    arena: { min: arena.min.map(Number), max: arena.max.map(Number) },
    obstacles: (raw.obstacles ?? []).map((b) => b.map(Number)),
    uavRadius: Number(raw.uav_radius ?? 0.1),
    sensorRange: Number(raw.sensors?.range ?? 0.5),
    sensorFovDeg: Number(raw.sensors?.fov_deg ?? 45),
    dt: Number(raw.dt ?? 0.02),
    uavs,
    uavCount,
    ids: uavs.map((u, i) => (Number.isInteger(u.id) ? u.id : i)),
    role,
    roleNames,
    leader,
    modeNames: (raw.modes ?? []).map(String),
    directionNames: (raw.directions ?? ['front', 'back', 'left', 'right', 'top', 'bottom']).map(String),
    frameCount,
    stride: Number(frames.stride ?? 1),
    t: numbers(frames.t, frameCount, 'frames.t'),
    positions, // frame-major, F x N x 3
    modes: bytesOf(frames, 'modes', cells),
    sensors: bytesOf(frames, 'sensors', cells),
    linked: bytesOf(frames, 'linked', cells),
    series: {
      minSeparation: numbers(series.min_separation_m, frameCount, 'series.min_separation_m'),
      formationError: numbers(series.formation_error_m, frameCount, 'series.formation_error_m'),
      messagesPerS: numbers(series.messages_per_s, frameCount, 'series.messages_per_s'),
    },
    metrics: raw.metrics && typeof raw.metrics === 'object' ? raw.metrics : {},
    events: Array.isArray(raw.events) ? raw.events : [],
    memory: decodeMemory(raw.memory, uavCount),
  };
}

// What the UAVs with a planning map remember seeing occupied at the end of the run
// (docs/report-data.md `memory`): UAV index -> { cellM, held, cells: Float32Array x, y, z }.
function decodeMemory(list, uavCount) {
  const memory = new Map();
  if (!Array.isArray(list)) return memory;
  for (const entry of list) {
    const uav = Number(entry?.uav);
    const count = Number(entry?.count ?? 0);
    if (!Number.isInteger(uav) || uav < 0 || uav >= uavCount || !Number.isInteger(count) || count < 0) {
      throw new DataError(`memory: a bad entry ${JSON.stringify({ uav: entry?.uav, count: entry?.count })}`);
    }
    const bytes = bytesOf(entry, 'cells', count * 12, `memory (UAV ${uav})`);
    const cells = bytes.byteOffset % 4 === 0
      ? new Float32Array(bytes.buffer, bytes.byteOffset, count * 3)
      : new Float32Array(bytes.slice().buffer);
    memory.set(uav, { cellM: Number(entry.cell_m ?? 0.5), held: Number(entry.held ?? count), cells });
  }
  return memory;
}

// Index of the last frame whose time is <= time (0 when before the first).
export function frameAt(t, time) {
  let lo = 0;
  let hi = t.length - 1;
  if (hi < 0 || time <= t[0]) return 0;
  if (time >= t[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return lo;
}

// The followers the paper's Fig. 4 shows: UAVs 2 and 4 when present, else the first two followers.
export function paperFollowers(run) {
  const followers = [];
  for (let i = 0; i < run.uavCount; ++i) if (run.leader[i] >= 0) followers.push(i);
  const index = (id) => run.ids.indexOf(id);
  const preferred = [index(2), index(4)].filter((i) => i >= 0 && run.leader[i] >= 0);
  return preferred.length === 2 ? preferred : followers.slice(0, 2);
}
