// The 3D replay: arena, floor grid, obstacles, UAVs (instanced), mode rings, links, trails and the
// sensor cones of the selected UAV. World frame is z-up (docs/scenario-format.md), so the camera's up is +z.
import {
  AmbientLight,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
  ConeGeometry,
  DirectionalLight,
  DoubleSide,
  DynamicDrawUsage,
  EdgesGeometry,
  Float32BufferAttribute,
  GridHelper,
  Group,
  HemisphereLight,
  InstancedBufferAttribute,
  InstancedMesh,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  PerspectiveCamera,
  Quaternion,
  Scene,
  ShaderMaterial,
  SphereGeometry,
  TorusGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ROLE_COLORS, modeColor } from './colors.js';

const AXES = [
  [1, 0, 0], // front
  [-1, 0, 0], // back
  [0, 1, 0], // left
  [0, -1, 0], // right
  [0, 0, 1], // top
  [0, 0, -1], // bottom
];

const TRAIL_VERTEX = /* glsl */ `
  attribute float frame;
  attribute vec3 color;
  uniform float uFrame;
  uniform float uTrail;
  varying float vAge;
  varying vec3 vColor;
  void main() {
    vAge = (uFrame - frame) / uTrail;
    vColor = color;
    gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
  }
`;
const TRAIL_FRAGMENT = /* glsl */ `
  uniform float uOpacity;
  varying float vAge;
  varying vec3 vColor;
  void main() {
    if (vAge < 0.0 || vAge > 1.0) discard;
    gl_FragColor = vec4(vColor, uOpacity * (1.0 - 0.8 * vAge));
  }
`;

export class Replay {
  constructor(container, run) {
    this.container = container;
    this.run = run;
    this.frame = 0;
    this.selected = -1;
    this.memoryMesh = null;
    this.memoryShown = 0;
    this.follow = false;
    this.needsRender = true;
    this.listeners = { pick: [] };

    const { arena } = run;
    this.center = new Vector3(
      (arena.min[0] + arena.max[0]) / 2,
      (arena.min[1] + arena.max[1]) / 2,
      (arena.min[2] + arena.max[2]) / 2,
    );
    this.extent = new Vector3(
      arena.max[0] - arena.min[0],
      arena.max[1] - arena.min[1],
      arena.max[2] - arena.min[2],
    );
    this.diagonal = this.extent.length();

    this.camera = new PerspectiveCamera(45, 1, Math.max(0.01, this.diagonal / 5000), this.diagonal * 20);
    this.camera.up.set(0, 0, 1);
    this.scene = new Scene();
    this.scene.background = new Color('#14171c');

    this.renderer = null;
    try {
      // multisampling costs most where it matters least: thousands of small spheres
      this.renderer = new WebGLRenderer({ antialias: run.uavCount <= 200, powerPreference: 'high-performance' });
    } catch (error) {
      this.webglError = error?.message ?? String(error);
    }
    const eventTarget = this.renderer ? this.renderer.domElement : container;
    if (this.renderer) {
      this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
      this.renderer.domElement.className = 'scene-canvas';
      container.prepend(this.renderer.domElement);
    }
    this.controls = new OrbitControls(this.camera, eventTarget);
    this.controls.addEventListener('change', () => (this.needsRender = true));

    this.buildLights();
    this.buildArena();
    this.buildObstacles();
    this.buildUavs();
    this.buildLinks();
    performance.mark('triflock:scene-objects');
    this.buildTrails();
    performance.mark('triflock:trails');
    this.buildCones();
    this.resize();
    this.resetView();
    this.setFrame(0);

    this.attachPicking(eventTarget);
    new ResizeObserver(() => this.resize()).observe(container);
  }

  get webgl() {
    return this.renderer !== null;
  }

  on(name, fn) {
    this.listeners[name].push(fn);
  }

  // --- construction

  buildLights() {
    this.scene.add(new HemisphereLight('#dfe8ff', '#30343c', 1.6));
    this.scene.add(new AmbientLight('#ffffff', 0.25));
    const sun = new DirectionalLight('#ffffff', 1.4);
    sun.position.set(-0.4, -0.6, 1).multiplyScalar(this.diagonal);
    this.scene.add(sun);
  }

  buildArena() {
    const { arena } = this.run;
    const box = new BoxGeometry(this.extent.x, this.extent.y, this.extent.z);
    const frame = new LineSegments(new EdgesGeometry(box), new LineBasicMaterial({ color: '#5c6773' }));
    frame.position.copy(this.center);
    this.scene.add(frame);
    box.dispose();

    // 1 m cells (coarser for huge arenas), on the floor: the arena's min z
    const size = Math.max(this.extent.x, this.extent.y);
    let cell = 1;
    while (size / cell > 200) cell *= 2;
    const divisions = Math.ceil(size / cell);
    const grid = new GridHelper(divisions * cell, divisions, '#3c4450', '#262c34');
    grid.rotation.x = Math.PI / 2;
    grid.position.set(this.center.x, this.center.y, arena.min[2] + 1e-3);
    this.scene.add(grid);
  }

  buildObstacles() {
    const boxes = this.run.obstacles;
    if (boxes.length === 0) return;
    const mesh = new InstancedMesh(
      new BoxGeometry(1, 1, 1),
      new MeshStandardMaterial({ color: '#7d8794', roughness: 0.9, transparent: true, opacity: 0.72 }),
      boxes.length,
    );
    const edges = new Float32Array(boxes.length * 24 * 3);
    const unitEdges = new EdgesGeometry(new BoxGeometry(1, 1, 1)).getAttribute('position').array;
    const m = mesh.instanceMatrix.array;
    boxes.forEach((b, i) => {
      const sx = b[3] - b[0];
      const sy = b[4] - b[1];
      const sz = b[5] - b[2];
      const cx = (b[0] + b[3]) / 2;
      const cy = (b[1] + b[4]) / 2;
      const cz = (b[2] + b[5]) / 2;
      m.set([sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, sz, 0, cx, cy, cz, 1], i * 16);
      for (let k = 0; k < unitEdges.length; k += 3) {
        const o = i * 72 + k;
        edges[o] = cx + unitEdges[k] * sx;
        edges[o + 1] = cy + unitEdges[k + 1] * sy;
        edges[o + 2] = cz + unitEdges[k + 2] * sz;
      }
    });
    mesh.instanceMatrix.needsUpdate = true;
    mesh.computeBoundingSphere();
    this.scene.add(mesh);
    const lines = new BufferGeometry();
    lines.setAttribute('position', new BufferAttribute(edges, 3));
    this.scene.add(new LineSegments(lines, new LineBasicMaterial({ color: '#aab4c0' })));
  }

  buildUavs() {
    const { uavCount, role, roleNames, uavRadius, modeNames } = this.run;
    this.displayScale = 1;
    const coarse = uavCount > 200; // fewer triangles per UAV for big swarms
    this.bodies = new InstancedMesh(
      coarse ? new SphereGeometry(1, 8, 6) : new SphereGeometry(1, 16, 10),
      new MeshStandardMaterial({ roughness: 0.45, metalness: 0.1 }),
      Math.max(1, uavCount),
    );
    this.bodies.count = uavCount;
    this.bodies.instanceMatrix.setUsage(DynamicDrawUsage);
    this.bodies.frustumCulled = false;
    const roleColor = roleNames.map((r) => new Color(ROLE_COLORS[r]));
    for (let i = 0; i < uavCount; ++i) this.bodies.setColorAt(i, roleColor[role[i]]);
    if (this.bodies.instanceColor) this.bodies.instanceColor.needsUpdate = true;
    this.scene.add(this.bodies);

    // a ring around each UAV in the colour of its mode
    this.modePalette = modeNames.map((name, i) => new Color(modeColor(name, i)));
    this.rings = new InstancedMesh(
      coarse ? new TorusGeometry(1.75, 0.32, 3, 12) : new TorusGeometry(1.75, 0.32, 6, 20),
      new MeshBasicMaterial({ color: '#ffffff' }),
      Math.max(1, uavCount),
    );
    this.rings.count = uavCount;
    this.rings.instanceMatrix.setUsage(DynamicDrawUsage);
    this.rings.instanceColor = new InstancedBufferAttribute(new Float32Array(Math.max(1, uavCount) * 3), 3);
    this.rings.instanceColor.setUsage(DynamicDrawUsage);
    this.rings.frustumCulled = false;
    this.scene.add(this.rings);

    this.highlight = new Mesh(
      new SphereGeometry(1, 10, 6),
      new MeshBasicMaterial({ color: '#ffffff', wireframe: true, transparent: true, opacity: 0.45 }),
    );
    this.highlight.visible = false;
    this.scene.add(this.highlight);

    this.radius = uavRadius;
    // spheres smaller than about a 400th of the arena are invisible from the default view
    const auto = Math.max(1, (this.diagonal / 400) / uavRadius);
    this.displayScale = [1, 2, 4, 8].reduce((best, s) => (Math.abs(s - auto) < Math.abs(best - auto) ? s : best), 1);
  }

  buildLinks() {
    const { uavCount, leader } = this.run;
    const pairs = [];
    const firstFollower = new Int32Array(uavCount).fill(-1);
    for (let i = 0; i < uavCount; ++i) {
      const l = leader[i];
      if (l < 0 || l >= uavCount) continue;
      pairs.push(l, i);
      // close the triangle between the two followers of one leader
      if (firstFollower[l] < 0) firstFollower[l] = i;
      else pairs.push(firstFollower[l], i);
    }
    this.linkPairs = Int32Array.from(pairs);
    const geometry = new BufferGeometry();
    const position = new BufferAttribute(new Float32Array(pairs.length * 3), 3);
    position.setUsage(DynamicDrawUsage);
    geometry.setAttribute('position', position);
    this.links = new LineSegments(
      geometry,
      new LineBasicMaterial({ color: '#e8edf3', transparent: true, opacity: 0.7 }),
    );
    this.links.frustumCulled = false;
    this.scene.add(this.links);
  }

  buildTrails() {
    const { uavCount: n, frameCount: f, positions, role, roleNames } = this.run;
    // UAV-major copy so each UAV's trail is one contiguous strip of segments
    const pos = new Float32Array(n * f * 3);
    const frame = new Float32Array(n * f);
    const color = new Float32Array(n * f * 3);
    const roleColor = roleNames.map((r) => new Color(ROLE_COLORS[r]));
    for (let i = 0; i < n; ++i) {
      const c = roleColor[role[i]];
      for (let k = 0; k < f; ++k) {
        const src = (k * n + i) * 3;
        const dst = i * f + k;
        pos[dst * 3] = positions[src];
        pos[dst * 3 + 1] = positions[src + 1];
        pos[dst * 3 + 2] = positions[src + 2];
        frame[dst] = k;
        color[dst * 3] = c.r;
        color[dst * 3 + 1] = c.g;
        color[dst * 3 + 2] = c.b;
      }
    }
    // segments ordered by frame, so the trail window [now - length, now] is one draw range
    const index = new Uint32Array(Math.max(0, n * (f - 1) * 2));
    let w = 0;
    for (let k = 0; k + 1 < f; ++k) {
      for (let i = 0; i < n; ++i) {
        index[w++] = i * f + k;
        index[w++] = i * f + k + 1;
      }
    }
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new BufferAttribute(pos, 3));
    geometry.setAttribute('frame', new BufferAttribute(frame, 1));
    geometry.setAttribute('color', new BufferAttribute(color, 3));
    geometry.setIndex(new BufferAttribute(index, 1));
    this.trailUniforms = { uFrame: { value: 0 }, uTrail: { value: 1e9 }, uOpacity: { value: 0.75 } };
    this.trails = new LineSegments(
      geometry,
      new ShaderMaterial({
        uniforms: this.trailUniforms,
        vertexShader: TRAIL_VERTEX,
        fragmentShader: TRAIL_FRAGMENT,
        transparent: true,
        depthWrite: false,
      }),
    );
    this.trails.frustumCulled = false;
    this.scene.add(this.trails);
  }

  buildCones() {
    const { sensorRange: range, sensorFovDeg: fov } = this.run;
    const radius = range * Math.tan(((fov / 2) * Math.PI) / 180);
    const geometry = new ConeGeometry(radius, range, 24, 1, true);
    geometry.translate(0, -range / 2, 0); // apex at the origin, opening along -y
    this.cones = new Group();
    this.coneMaterials = [];
    const down = new Vector3(0, -1, 0);
    for (const axis of AXES) {
      const material = new MeshBasicMaterial({
        color: '#9fb3c8',
        transparent: true,
        opacity: 0.1,
        side: DoubleSide,
        depthWrite: false,
      });
      const cone = new Mesh(geometry, material);
      cone.quaternion.copy(new Quaternion().setFromUnitVectors(down, new Vector3(...axis)));
      this.cones.add(cone);
      this.coneMaterials.push(material);
    }
    this.cones.visible = false;
    this.showCones = true;
    this.scene.add(this.cones);
  }

  // --- state

  position(id, frame = this.frame, out = new Vector3()) {
    const k = (frame * this.run.uavCount + id) * 3;
    const p = this.run.positions;
    return out.set(p[k], p[k + 1], p[k + 2]);
  }

  setFrame(frame) {
    const { uavCount: n, frameCount, positions, modes, linked } = this.run;
    if (frameCount === 0) return;
    const previousTarget = this.selected >= 0 ? this.position(this.selected) : null;
    this.frame = Math.max(0, Math.min(frameCount - 1, frame | 0));
    const base = this.frame * n;
    const s = this.radius * this.displayScale;
    const bm = this.bodies.instanceMatrix.array;
    const rm = this.rings.instanceMatrix.array;
    const rc = this.rings.instanceColor.array;
    for (let i = 0; i < n; ++i) {
      const k = (base + i) * 3;
      const o = i * 16;
      bm[o] = s; bm[o + 5] = s; bm[o + 10] = s; bm[o + 15] = 1;
      bm[o + 12] = positions[k]; bm[o + 13] = positions[k + 1]; bm[o + 14] = positions[k + 2];
      rm[o] = s; rm[o + 5] = s; rm[o + 10] = s; rm[o + 15] = 1;
      rm[o + 12] = positions[k]; rm[o + 13] = positions[k + 1]; rm[o + 14] = positions[k + 2];
      const c = this.modePalette[modes[base + i]];
      if (c) { rc[i * 3] = c.r; rc[i * 3 + 1] = c.g; rc[i * 3 + 2] = c.b; }
    }
    this.bodies.instanceMatrix.needsUpdate = true;
    this.rings.instanceMatrix.needsUpdate = true;
    this.rings.instanceColor.needsUpdate = true;

    // links: a hidden link collapses to a point
    const lp = this.links.geometry.getAttribute('position');
    const la = lp.array;
    const pairs = this.linkPairs;
    for (let j = 0; j < pairs.length; j += 2) {
      const a = pairs[j];
      const b = pairs[j + 1];
      // a leader link shows while the follower follows; a sibling edge while both do
      const aFollows = this.run.leader[b] === a ? 1 : linked[base + a];
      const on = linked[base + b] && aFollows;
      const ka = (base + a) * 3;
      const kb = (base + (on ? b : a)) * 3;
      la.set(positions.subarray(ka, ka + 3), j * 3);
      la.set(positions.subarray(kb, kb + 3), j * 3 + 3);
    }
    lp.needsUpdate = true;

    this.trailUniforms.uFrame.value = this.frame;
    this.updateTrailRange();
    this.updateSelection(previousTarget);
    this.needsRender = true;
  }

  // the cells the selected UAV's planning map remembers as occupied (at the end
  // of the run), drawn faintly; nothing for a UAV without a map
  showMemory(id) {
    if (this.memoryMesh) {
      this.scene.remove(this.memoryMesh);
      this.memoryMesh.geometry.dispose();
      this.memoryMesh.material.dispose();
      this.memoryMesh = null;
    }
    this.memoryShown = 0;
    const memory = id >= 0 ? this.run.memory.get(id) : undefined;
    if (!memory || memory.cells.length === 0) return;
    const count = memory.cells.length / 3;
    const side = memory.cellM * 0.92;
    const mesh = new InstancedMesh(
      new BoxGeometry(side, side, side),
      new MeshStandardMaterial({ color: '#ffb347', transparent: true, opacity: 0.18, depthWrite: false }),
      count,
    );
    const m = mesh.instanceMatrix.array;
    for (let i = 0; i < count; ++i) {
      const c = memory.cells;
      m.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, c[3 * i], c[3 * i + 1], c[3 * i + 2], 1], i * 16);
    }
    mesh.instanceMatrix.needsUpdate = true;
    mesh.computeBoundingSphere();
    this.scene.add(mesh);
    this.memoryMesh = mesh;
    this.memoryShown = count;
  }

  updateSelection(previousTarget) {
    const id = this.selected;
    if (id < 0) {
      this.highlight.visible = false;
      this.cones.visible = false;
      return;
    }
    const p = this.position(id);
    this.highlight.visible = true;
    this.highlight.position.copy(p);
    this.highlight.scale.setScalar(this.radius * this.displayScale * 2.4);
    this.cones.visible = this.showCones;
    this.cones.position.copy(p);
    const bits = this.run.sensors[this.frame * this.run.uavCount + id];
    this.coneMaterials.forEach((m, d) => {
      const active = (bits >> d) & 1;
      m.color.set(active ? '#ff4d4d' : '#9fb3c8');
      m.opacity = active ? 0.5 : 0.1;
    });
    if (this.follow && previousTarget) {
      const delta = p.clone().sub(previousTarget);
      this.camera.position.add(delta);
      this.controls.target.add(delta);
      this.controls.update();
    }
  }

  select(id) {
    this.selected = id >= 0 && id < this.run.uavCount ? id : -1;
    this.showMemory(this.selected);
    this.updateSelection(null);
    if (this.follow && this.selected >= 0) this.centerOn(this.selected);
    this.needsRender = true;
  }

  setFollow(on) {
    this.follow = on;
    if (on && this.selected >= 0) this.centerOn(this.selected);
  }

  centerOn(id) {
    const p = this.position(id);
    const delta = p.clone().sub(this.controls.target);
    this.camera.position.add(delta);
    this.controls.target.copy(p);
    this.controls.update();
    this.needsRender = true;
  }

  updateTrailRange() {
    const n = this.run.uavCount;
    const length = Math.min(this.trailUniforms.uTrail.value, this.run.frameCount);
    const first = Math.max(0, Math.floor(this.frame - length));
    this.trails.geometry.setDrawRange(first * n * 2, Math.max(0, this.frame - first) * n * 2);
  }

  setTrailsVisible(on) { this.trails.visible = on; this.needsRender = true; }
  setTrailSeconds(seconds) {
    const { t, frameCount } = this.run;
    const span = frameCount > 1 ? (t[frameCount - 1] - t[0]) / (frameCount - 1) : 1;
    this.trailUniforms.uTrail.value = Number.isFinite(seconds) ? Math.max(1, seconds / (span || 1)) : 1e9;
    this.updateTrailRange();
    this.needsRender = true;
  }
  setLinksVisible(on) { this.links.visible = on; this.needsRender = true; }
  setModesVisible(on) { this.rings.visible = on; this.needsRender = true; }
  setConesVisible(on) { this.showCones = on; this.updateSelection(null); this.needsRender = true; }
  setDisplayScale(scale) { this.displayScale = scale; this.setFrame(this.frame); }

  // --- camera

  resetView() {
    const d = Math.max(this.extent.x, this.extent.y, this.extent.z * 2);
    this.controls.target.copy(this.center);
    this.camera.position.set(
      this.center.x - 0.55 * d,
      this.center.y - 0.95 * d,
      this.center.z + 0.75 * d,
    );
    this.controls.update();
    this.needsRender = true;
  }

  topView() {
    const d = Math.max(this.extent.x, this.extent.y / this.camera.aspect) * 1.25;
    this.controls.target.copy(this.center);
    this.camera.position.set(this.center.x, this.center.y - 1e-3 * d, this.center.z + d);
    this.controls.update();
    this.needsRender = true;
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderer?.setSize(w, h, false);
    this.needsRender = true;
  }

  // CSS pixels relative to the viewport element's top-left, or null when behind the camera
  project(id, frame = this.frame) {
    const v = this.position(id, frame).project(this.camera);
    if (v.z > 1 || v.z < -1) return null;
    return {
      x: ((v.x + 1) / 2) * this.container.clientWidth,
      y: ((1 - v.y) / 2) * this.container.clientHeight,
    };
  }

  attachPicking(target) {
    let down = null;
    target.addEventListener('pointerdown', (e) => (down = { x: e.clientX, y: e.clientY }));
    target.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 4) return;
      const rect = this.container.getBoundingClientRect();
      const x = e.clientX - rect.left;
      const y = e.clientY - rect.top;
      let best = -1;
      let bestD = 14; // px
      for (let i = 0; i < this.run.uavCount; ++i) {
        const p = this.project(i);
        if (!p) continue;
        const d = Math.hypot(p.x - x, p.y - y);
        if (d < bestD) { bestD = d; best = i; }
      }
      for (const fn of this.listeners.pick) fn(best);
    });
  }

  render() {
    if (!this.renderer || !this.needsRender) return false;
    this.needsRender = false;
    this.renderer.render(this.scene, this.camera);
    if (this.renderer.info.render.frame === 1) performance.mark('triflock:first-render');
    return true;
  }
}
