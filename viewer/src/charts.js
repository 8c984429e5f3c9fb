// uPlot charts: x, y, z against time (Fig. 4), separation and formation error, messages per second.
// Every chart shares one cursor, shows the replay time as a vertical marker and seeks on click.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import { SERIES_COLORS } from './colors.js';

const SYNC_KEY = 'triflock';

function markerPlugin(charts) {
  return {
    hooks: {
      init: (u) => {
        const marker = document.createElement('div');
        marker.className = 'time-marker';
        u.over.appendChild(marker);
        u.triflockMarker = marker;
      },
      setSize: (u) => charts.placeMarker(u),
    },
  };
}

export class Charts {
  constructor(run, elements, onSeek) {
    this.run = run;
    this.elements = elements;
    this.onSeek = onSeek;
    this.time = Array.from(run.t);
    this.plots = {};
    this.currentTime = this.time[0] ?? 0;
    this.trajectoryIds = [];
    this.buildSeries();
    new ResizeObserver(() => this.resize()).observe(elements.x.parentElement);
  }

  width(element) {
    return Math.max(240, element.clientWidth || element.parentElement.clientWidth || 600);
  }

  options(element, title, yLabel, series, extra = {}) {
    return {
      title,
      width: this.width(element),
      height: 170,
      cursor: { sync: { key: SYNC_KEY, setSeries: false }, drag: { x: true, y: false } },
      legend: { live: true },
      scales: { x: { time: false } },
      axes: [
        { stroke: '#aab4c0', grid: { stroke: '#2a3038' }, ticks: { stroke: '#2a3038' }, label: 't (s)', labelSize: 18 },
        { stroke: '#aab4c0', grid: { stroke: '#2a3038' }, ticks: { stroke: '#2a3038' }, label: yLabel, labelSize: 18, size: 52 },
      ],
      series: [{ label: 't (s)', value: (u, v) => (v == null ? '—' : v.toFixed(2)) }, ...series],
      plugins: [markerPlugin(this)],
      ...extra,
    };
  }

  make(key, element, opts, data) {
    this.plots[key]?.destroy();
    element.replaceChildren();
    const plot = new uPlot(opts, data, element);
    plot.over.addEventListener('click', () => {
      if (plot.cursor.idx != null && plot.select.width === 0) this.onSeek(plot.cursor.idx);
    });
    this.plots[key] = plot;
    this.placeMarker(plot);
    return plot;
  }

  buildSeries() {
    const { run, elements } = this;
    const { minSeparation, formationError, messagesPerS } = run.series;
    const toArray = (a) => Array.from(a, (v) => (Number.isFinite(v) ? v : null));
    const contact = 2 * run.uavRadius;
    this.make('separation', elements.separation, this.options(elements.separation, '', 'm', [
      { label: 'min separation (m)', stroke: SERIES_COLORS[1], width: 1.5, spanGaps: false },
      { label: 'formation error rms (m)', stroke: SERIES_COLORS[0], width: 1.5 },
      { label: 'contact 2r (m)', stroke: '#8d99ae', width: 1, dash: [4, 4], points: { show: false } },
    ]), [this.time, toArray(minSeparation), toArray(formationError), this.time.map(() => contact)]);
    this.make('messages', elements.messages, this.options(elements.messages, '', 'msg/s', [
      { label: 'messages sent per s', stroke: SERIES_COLORS[2], width: 1.5, fill: 'rgba(123,211,137,0.12)' },
    ]), [this.time, toArray(messagesPerS)]);
  }

  // x, y, z of the given UAVs (indices into run.uavs); labels say which is the leader
  setTrajectoryUavs(ids) {
    const { run, elements } = this;
    this.trajectoryIds = ids.slice();
    const n = run.uavCount;
    const f = run.frameCount;
    const p = run.positions;
    const series = ids.map((id, j) => ({
      label: `UAV ${run.ids[id]} (${run.roleNames[run.role[id]]})`,
      stroke: SERIES_COLORS[j % SERIES_COLORS.length],
      width: j === 0 ? 2 : 1.5,
    }));
    ['x', 'y', 'z'].forEach((axis, a) => {
      const columns = ids.map((id) => {
        const c = new Array(f);
        for (let k = 0; k < f; ++k) c[k] = p[(k * n + id) * 3 + a];
        return c;
      });
      this.make(axis, elements[axis], this.options(elements[axis], '', `${axis} (m)`, series), [this.time, ...columns]);
    });
  }

  setTime(time) {
    this.currentTime = time;
    for (const plot of Object.values(this.plots)) this.placeMarker(plot);
  }

  placeMarker(plot) {
    const marker = plot.triflockMarker;
    if (!marker) return;
    const left = plot.valToPos(this.currentTime, 'x');
    marker.style.transform = `translateX(${Number.isFinite(left) ? left : -10}px)`;
  }

  resize() {
    for (const [key, plot] of Object.entries(this.plots)) {
      const w = this.width(this.elements[key]);
      if (Math.abs(plot.width - w) > 1) plot.setSize({ width: w, height: plot.height });
    }
  }

  sampleCounts() {
    const out = {};
    for (const [key, plot] of Object.entries(this.plots)) {
      out[key] = plot.data[0].length;
      out[`${key}_series`] = plot.data.slice(1).map((s) => s.filter((v) => v != null).length);
    }
    return out;
  }
}
