// triflock report: reads the embedded run, builds the 3D replay, charts and panels, and runs the
// timeline. window.__triflock is a small read-only hook for the browser test.
import './style.css';
import { DataError, decodeRun, frameAt, paperFollowers, readEmbedded } from './data.js';
import { Replay } from './scene.js';
import { Charts } from './charts.js';
import { EventList, formatValue, renderLegend, renderMetrics, renderUavInfo } from './panels.js';

const $ = (id) => document.getElementById(id);

function fail(message) {
  const box = $('fatal');
  box.textContent = message;
  box.hidden = false;
  $('app').hidden = true;
}

function start() {
  const loadStart = performance.now();
  const raw = readEmbedded();
  if (raw === null) {
    fail('This is the bare report template: no run is embedded. `triflock run SCENARIO` writes report.html with the run inside.');
    return;
  }
  performance.mark('triflock:parsed');
  const run = decodeRun(raw);
  performance.mark('triflock:decoded');
  if (run.frameCount === 0 || run.uavCount === 0) {
    fail('The run holds no frames to replay.');
    return;
  }

  // header: the scenario name is user text
  document.title = `${run.name} — triflock report`;
  $('run-name').textContent = run.name;
  const success = run.metrics.success;
  const status = $('run-status');
  status.textContent = success === true ? 'mission accomplished' : success === false ? 'mission failed' : 'no verdict';
  status.classList.add(success === true ? 'ok' : 'bad');
  const duration = run.t[run.frameCount - 1] - run.t[0];
  $('run-summary').textContent =
    `${run.uavCount.toLocaleString('en-US')} UAVs · ${run.obstacles.length.toLocaleString('en-US')} obstacles · ` +
    `${formatValue(duration)} s · ${run.frameCount.toLocaleString('en-US')} frames (every ${run.stride} steps)`;

  const replay = new Replay($('viewport'), run);
  if (!replay.webgl) {
    const msg = $('webgl-message');
    msg.textContent = `3D view unavailable: this browser could not create a WebGL context (${replay.webglError ?? 'unknown error'}). Charts, metrics and events still work.`;
    msg.hidden = false;
  }
  performance.mark('triflock:scene');
  renderLegend($('legend'), run);
  renderMetrics($('metrics'), run.metrics);

  // --- timeline
  const scrubber = $('scrubber');
  const playButton = $('play');
  const speedSelect = $('speed');
  const timeLabel = $('time-label');
  scrubber.max = String(run.frameCount - 1);
  const speeds = [...speedSelect.options].map((o) => Number(o.value));
  speedSelect.value = String(speeds.find((s) => s >= duration / 60) ?? speeds[speeds.length - 1]);

  let playing = false;
  let playTime = run.t[0];
  let lastTick = 0;

  const charts = new Charts(run, {
    x: $('chart-x'), y: $('chart-y'), z: $('chart-z'),
    separation: $('chart-separation'), messages: $('chart-messages'),
  }, (frame) => seek(frame));

  const baseIds = [0, ...paperFollowers(run)].filter((v, i, a) => v < run.uavCount && a.indexOf(v) === i);
  const setChartUavs = () => {
    const ids = baseIds.slice();
    if (replay.selected >= 0 && !ids.includes(replay.selected)) ids.push(replay.selected);
    charts.setTrajectoryUavs(ids);
    charts.setTime(run.t[replay.frame]);
  };

  function showFrame(frame) {
    replay.setFrame(frame);
    const f = replay.frame;
    scrubber.value = String(f);
    timeLabel.textContent = `t = ${run.t[f].toFixed(2)} s`;
    charts.setTime(run.t[f]);
    renderUavInfo($('uav-info'), run, replay.selected, f);
  }

  function seek(frame) {
    showFrame(frame);
    playTime = run.t[replay.frame];
  }

  function setPlaying(on) {
    playing = on && run.frameCount > 1;
    if (playing && replay.frame >= run.frameCount - 1) seek(0);
    playButton.textContent = playing ? 'Pause' : 'Play';
    lastTick = performance.now();
  }

  playButton.addEventListener('click', () => setPlaying(!playing));
  scrubber.addEventListener('input', () => {
    seek(Number(scrubber.value));
  });
  document.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement && e.target.type !== 'range' && e.target.type !== 'checkbox') return;
    if (e.target instanceof HTMLSelectElement) return;
    if (e.code === 'Space') { e.preventDefault(); setPlaying(!playing); }
    else if (e.code === 'ArrowRight' && e.target !== scrubber) seek(replay.frame + 1);
    else if (e.code === 'ArrowLeft' && e.target !== scrubber) seek(replay.frame - 1);
  });

  // --- selection and toggles
  const pick = $('pick');
  const options = document.createDocumentFragment();
  for (let i = 0; i < run.uavCount; ++i) {
    const o = document.createElement('option');
    o.value = String(i);
    o.textContent = `${run.ids[i]} (${run.roleNames[run.role[i]]})`;
    options.append(o);
  }
  pick.append(options);
  const label = $('uav-label');
  const events = new EventList(run, {
    list: $('events'), type: $('event-type'), selectedOnly: $('event-selected-only'), count: $('event-count'),
  }, (event) => {
    const index = run.ids.indexOf(event.uav);
    if (index >= 0) select(index);
    seek(frameAt(run.t, Number(event.t)));
  });

  function select(id) {
    replay.select(id);
    pick.value = String(replay.selected);
    events.setSelected(replay.selected);
    label.hidden = replay.selected < 0;
    setChartUavs();
    renderUavInfo($('uav-info'), run, replay.selected, replay.frame);
  }
  replay.on('pick', (id) => select(id));
  pick.addEventListener('change', () => select(Number(pick.value)));
  const bindCheck = (id, fn) => { const c = $(id); c.addEventListener('change', () => fn(c.checked)); fn(c.checked); };
  bindCheck('follow', (on) => replay.setFollow(on));
  bindCheck('show-trails', (on) => replay.setTrailsVisible(on));
  bindCheck('show-links', (on) => replay.setLinksVisible(on));
  bindCheck('show-cones', (on) => replay.setConesVisible(on));
  bindCheck('show-modes', (on) => replay.setModesVisible(on));
  const trail = $('trail-length');
  trail.value = run.uavCount > 100 ? '20' : 'Infinity';
  trail.addEventListener('change', () => replay.setTrailSeconds(Number(trail.value)));
  replay.setTrailSeconds(Number(trail.value));
  const scale = $('uav-scale');
  scale.value = String(replay.displayScale);
  scale.addEventListener('change', () => replay.setDisplayScale(Number(scale.value)));
  $('view-reset').addEventListener('click', () => replay.resetView());
  $('view-top').addEventListener('click', () => replay.topView());

  // --- loop: advance when playing, render only when something changed
  function tick(now) {
    if (playing) {
      playTime += ((now - lastTick) / 1000) * Number(speedSelect.value);
      const last = run.t[run.frameCount - 1];
      if (playTime >= last) { playTime = last; setPlaying(false); }
      const f = frameAt(run.t, playTime);
      if (f !== replay.frame) showFrame(f);
    }
    lastTick = now;
    if (replay.render() && replay.selected >= 0) {
      const p = replay.project(replay.selected);
      label.hidden = !p;
      if (p) {
        const cell = replay.frame * run.uavCount + replay.selected;
        label.textContent = `UAV ${run.ids[replay.selected]} · ${run.modeNames[run.modes[cell]] ?? ''}`;
        label.style.transform = `translate(${p.x + 10}px, ${p.y - 24}px)`;
      }
    }
    requestAnimationFrame(tick);
  }

  setChartUavs();
  seek(0);
  performance.mark('triflock:charts');
  requestAnimationFrame(tick);

  const loadMs = performance.now() - loadStart;
  const hook = {
    version: 1,
    name: run.name,
    uavCount: run.uavCount,
    frameCount: run.frameCount,
    loadMs,
    webgl: replay.webgl,
    get frame() { return replay.frame; },
    get time() { return run.t[replay.frame]; },
    get selected() { return replay.selected; },
    get playing() { return playing; },
    // UAVs the scene draws: one instance each
    drawnUavCount: () => (replay.webgl && replay.bodies.visible ? replay.bodies.count : 0),
    // page (CSS pixel) coordinates of a UAV's centre at the current frame, or null behind the camera
    screenPositionOf: (id) => {
      const p = replay.project(id);
      if (!p) return null;
      const r = $('viewport').getBoundingClientRect();
      return { x: r.left + p.x, y: r.top + p.y };
    },
    worldPositionOf: (id) => replay.position(id).toArray(),
    chartSampleCounts: () => charts.sampleCounts(),
    chartUavs: () => charts.trajectoryIds.map((i) => run.ids[i]),
    eventCount: () => events.count,
    // remembered cells (planning map) drawn for the selected UAV
    rememberedCellsDrawn: () => replay.memoryShown ?? 0,
    renderedFrames: () => replay.renderer?.info.render.frame ?? 0,
  };
  Object.defineProperty(window, '__triflock', { value: Object.freeze(hook), writable: false });
  document.documentElement.dataset.triflockReady = 'true';
}

try {
  start();
} catch (error) {
  fail(error instanceof DataError ? `Cannot show this report: ${error.message}` : `The report failed to start: ${error?.message ?? error}`);
  if (!(error instanceof DataError)) throw error;
}
