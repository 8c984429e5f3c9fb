// The side panels: metrics summary, event list, selected-UAV details and the legend.
// Every string that comes from the run (scenario name, event fields, metric keys) is set with
// textContent, never as markup.
import { MODE_COLORS, ROLE_COLORS, modeColor } from './colors.js';

export function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = String(text);
  return e;
}

export function formatValue(v) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v === 'number') {
    if (!Number.isFinite(v)) return String(v);
    if (Number.isInteger(v)) return v.toLocaleString('en-US');
    const abs = Math.abs(v);
    return abs >= 1000 ? v.toFixed(1) : abs >= 1 ? v.toFixed(3) : v.toPrecision(3);
  }
  if (typeof v === 'object') return JSON.stringify(v);
  return String(v);
}

function flatten(object, prefix = '', out = []) {
  for (const [key, value] of Object.entries(object)) {
    const path = prefix ? `${prefix}.${key}` : key;
    if (value && typeof value === 'object' && !Array.isArray(value)) flatten(value, path, out);
    else out.push([path, value]);
  }
  return out;
}

// the order the README lists them; keys it does not name follow, wall time last
const METRIC_ORDER = [
  'success', 'uav_count', 'steps', 'sim_time_s', 'time_to_goal_s', 'completion_time_s', 'collisions',
  'min_separation_m', 'min_clearance_m', 'path_length_m', 'formation_error_m', 'messages', 'follower_wait_s',
];

function orderedMetrics(metrics) {
  const rank = (key) => {
    if (key === 'wall_time_s') return METRIC_ORDER.length + 1;
    const i = METRIC_ORDER.indexOf(key);
    return i < 0 ? METRIC_ORDER.length : i;
  };
  const keys = Object.keys(metrics);
  keys.sort((a, b) => rank(a) - rank(b) || keys.indexOf(a) - keys.indexOf(b));
  return Object.fromEntries(keys.map((k) => [k, metrics[k]]));
}

export function renderMetrics(table, metrics) {
  const body = table.tBodies[0];
  body.replaceChildren();
  for (const [key, value] of flatten(orderedMetrics(metrics))) {
    const row = el('tr');
    row.append(el('th', '', key), el('td', '', formatValue(value)));
    if (key === 'success') row.className = value ? 'ok' : 'bad';
    if (key.startsWith('collisions.') && Number(value) > 0) row.className = 'bad';
    // planning memory: the UAVs whose goal the planning map proved unreachable
    if (key === 'unreachable' && Array.isArray(value) && value.length > 0) row.className = 'bad';
    body.append(row);
  }
}

export function describeEvent(event) {
  const parts = [];
  for (const [key, value] of Object.entries(event)) {
    if (key === 't' || key === 'uav' || key === 'type') continue;
    parts.push(key === 'mode' ? `→ ${formatValue(value)}` : `${key}=${formatValue(value)}`);
  }
  return parts.join(' ');
}

// A virtual list: only the rows in view exist in the DOM, so 5,000 events cost nothing to lay out.
const ROW_HEIGHT = 20; // px, matches .event in style.css

export class EventList {
  constructor(run, elements, onChoose) {
    this.run = run;
    this.elements = elements;
    this.onChoose = onChoose;
    this.selected = -1;
    this.shown = [];
    this.first = -1;
    this.last = -1;
    const types = [...new Set(run.events.map((e) => String(e.type ?? '')))].sort();
    for (const type of types) {
      const option = el('option', '', type);
      option.value = type;
      elements.type.append(option);
    }
    this.spacer = el('div', 'events-spacer');
    elements.list.replaceChildren(this.spacer);
    elements.type.addEventListener('change', () => this.filter());
    elements.selectedOnly.addEventListener('change', () => this.filter());
    let pending = false;
    elements.list.addEventListener('scroll', () => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(() => { pending = false; this.renderRows(); });
    });
    new ResizeObserver(() => this.renderRows()).observe(elements.list);
    this.filter();
  }

  setSelected(id) {
    this.selected = id;
    if (this.elements.selectedOnly.checked) this.filter();
  }

  filter() {
    const { type, selectedOnly, count } = this.elements;
    const wanted = type.value;
    const uav = selectedOnly.checked ? this.run.ids[this.selected] ?? null : undefined;
    this.shown = this.run.events.filter((event) =>
      (!wanted || String(event.type ?? '') === wanted) && (uav === undefined || event.uav === uav));
    this.spacer.style.height = `${this.shown.length * ROW_HEIGHT}px`;
    count.textContent = `(${this.shown.length.toLocaleString('en-US')} of ${this.run.events.length.toLocaleString('en-US')})`;
    this.first = this.last = -1;
    this.renderRows();
  }

  renderRows() {
    const list = this.elements.list;
    const height = list.clientHeight || 300;
    const first = Math.max(0, Math.floor(list.scrollTop / ROW_HEIGHT) - 5);
    const last = Math.min(this.shown.length, Math.ceil((list.scrollTop + height) / ROW_HEIGHT) + 5);
    if (first === this.first && last === this.last) return;
    this.first = first;
    this.last = last;
    const fragment = document.createDocumentFragment();
    for (let i = first; i < last; ++i) fragment.append(this.row(this.shown[i], i));
    this.spacer.replaceChildren(fragment);
  }

  row(event, index) {
    const item = el('div', `event event-${String(event.type ?? '').replace(/[^a-z0-9_-]/gi, '')}`);
    item.style.top = `${index * ROW_HEIGHT}px`;
    item.append(
      el('span', 'event-t', `${Number(event.t ?? 0).toFixed(2)} s`),
      el('span', 'event-uav', event.uav === undefined || event.uav === null ? '' : `UAV ${formatValue(event.uav)}`),
      el('span', 'event-type', formatValue(event.type)),
      el('span', 'event-detail', describeEvent(event)),
    );
    item.addEventListener('click', () => this.onChoose(event));
    return item;
  }

  get count() {
    return this.shown.length;
  }
}

export function renderUavInfo(dl, run, id, frame) {
  dl.replaceChildren();
  const add = (k, v) => dl.append(el('dt', '', k), el('dd', '', v));
  if (id < 0) {
    add('—', 'click a UAV or pick one');
    return;
  }
  const n = run.uavCount;
  const cell = frame * n + id;
  const k = cell * 3;
  const p = run.positions;
  const bits = run.sensors[cell];
  const active = run.directionNames.filter((_, d) => (bits >> d) & 1);
  const leader = run.leader[id];
  add('UAV', run.ids[id]);
  add('role', run.roleNames[run.role[id]]);
  add('leader', leader >= 0 ? `UAV ${run.ids[leader]}` : 'none');
  add('following', run.linked[cell] ? 'yes' : 'no');
  add('mode', run.modeNames[run.modes[cell]] ?? String(run.modes[cell]));
  add('position', `${p[k].toFixed(2)}, ${p[k + 1].toFixed(2)}, ${p[k + 2].toFixed(2)} m`);
  add('active sensors', active.length ? active.join(', ') : 'none');
  add('options', `${6 - active.length} free directions`);
  const memory = run.memory.get(id);
  if (memory) {
    const drawn = memory.cells.length / 3;
    add('remembers', `${memory.held} occupied cells of ${memory.cellM} m (planning map, at the end${drawn < memory.held ? `; ${drawn} drawn` : ''})`);
  }
  const unreachable = run.metrics.unreachable;
  if (Array.isArray(unreachable) && unreachable.includes(run.ids[id])) add('goal', 'unreachable (proved by its map)');
}

export function renderLegend(container, run) {
  container.replaceChildren();
  const group = (title, entries) => {
    const g = el('div', 'legend-group');
    g.append(el('div', 'legend-title', title));
    for (const [name, color, shape] of entries) {
      const row = el('div', 'legend-row');
      const swatch = el('span', `swatch ${shape}`);
      swatch.style.setProperty('--swatch', color);
      row.append(swatch, el('span', '', name));
      g.append(row);
    }
    container.append(g);
  };
  const roles = run.roleNames.filter((_, r) => run.role.includes(r));
  group('role (body)', roles.map((r) => [r, ROLE_COLORS[r], 'dot']));
  const names = run.modeNames.length ? run.modeNames : Object.keys(MODE_COLORS);
  group('mode (ring)', names.map((m, i) => [m, modeColor(m, i), 'ring']));
}
