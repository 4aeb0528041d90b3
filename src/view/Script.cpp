#include "view/Script.h"

namespace jitstar::view {

const char* const kViewStyle = R"CSS(
html,body{height:100%;margin:0}
body{display:flex;font-family:sans-serif;font-size:13px;color:#222;background:#fff}
#panel{width:320px;flex:none;box-sizing:border-box;padding:10px 12px;overflow:auto;
  border-right:1px solid #ccc;background:#fafafa}
#panel h2{font-size:15px;margin:0 0 8px 0;word-break:break-word}
#view{flex:1;position:relative;min-width:0;overflow:hidden}
#view canvas{display:block}
#controls{display:flex;flex-wrap:wrap;align-items:center;gap:6px}
#frame{flex:1;min-width:120px}
#frame-label{width:100%;color:#555}
#errors{color:#b00020;white-space:pre-wrap;font-family:monospace;border:1px solid #b00020;
  padding:4px;margin-bottom:8px}
.error{color:#b00020}
.hint{color:#666;font-size:11px}
.legend{list-style:none;padding:0;margin:4px 0}
.legend li{margin:2px 0;white-space:nowrap;overflow:hidden;text-overflow:ellipsis}
.swatch{display:inline-block;width:12px;height:12px;margin-right:6px;vertical-align:middle;
  border:1px solid #0003}
table{border-collapse:collapse;font-size:11px}
td,th{border:1px solid #ccc;padding:1px 4px;text-align:right}
td:first-child{text-align:left}
)CSS";

const char* const kErrorScript = R"JS(
(function () {
  function report(text) {
    var box = document.getElementById('errors');
    if (box) {
      box.hidden = false;
      box.textContent += text + '\n';
    }
    document.body.setAttribute('data-errors', String((+document.body.getAttribute('data-errors') || 0) + 1));
  }
  window.addEventListener('error', function (e) {
    report('error: ' + (e.message || e.type) + (e.filename ? ' (' + e.lineno + ':' + e.colno + ')' : ''));
  });
  window.addEventListener('unhandledrejection', function (e) {
    report('unhandled rejection: ' + (e.reason && e.reason.message ? e.reason.message : e.reason));
  });
  ['error', 'warn'].forEach(function (level) {
    var original = console[level];
    console[level] = function () {
      report('console.' + level + ': ' + Array.prototype.map.call(arguments, String).join(' '));
      return original.apply(console, arguments);
    };
  });
})();
)JS";

const char* const kViewScript = R"JS(function (THREE) {
  'use strict';
  const data = JSON.parse(document.getElementById('view-data').textContent);
  const robot = data.kind === 'robot';
  const body = document.body;
  const container = document.getElementById('view');
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);  // z up, as in ROS and MoveIt

  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(new THREE.Color('#e9edf2'));
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);

  // ---- helpers ----
  const v3 = (a, i) => new THREE.Vector3(a[i], a[i + 1], a[i + 2]);
  const lift = (p) => new THREE.Vector3(p[0], p[1], p.length > 2 ? p[2] : 0);
  const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 10, 1);
  const unitSphere = new THREE.SphereGeometry(1, 24, 16);
  const yAxis = new THREE.Vector3(0, 1, 0);
  /** Thick polyline segments (pairs of points) as one instanced mesh of cylinders. */
  function tubes(pairs, radius, colour) {
    const mesh = new THREE.InstancedMesh(unitCylinder,
        new THREE.MeshLambertMaterial({color: colour}), Math.max(pairs.length, 1));
    mesh.count = pairs.length;
    const m = new THREE.Matrix4(), q = new THREE.Quaternion(), s = new THREE.Vector3();
    pairs.forEach(([a, b], i) => {
      const d = new THREE.Vector3().subVectors(b, a);
      const length = d.length();
      q.setFromUnitVectors(yAxis, length > 0 ? d.clone().divideScalar(length) : yAxis);
      s.set(radius, Math.max(length, 1e-9), radius);
      m.compose(new THREE.Vector3().addVectors(a, b).multiplyScalar(0.5), q, s);
      mesh.setMatrixAt(i, m);
    });
    return mesh;
  }
  function chain(points) {
    const pairs = [];
    for (let i = 1; i < points.length; ++i) pairs.push([points[i - 1], points[i]]);
    return pairs;
  }
  function lineSegments(flat, dim, colour, opacity) {
    const positions = [];
    for (let i = 0; i + 2 * dim <= flat.length; i += 2 * dim) {
      positions.push(flat[i], flat[i + 1], dim > 2 ? flat[i + 2] : 0,
          flat[i + dim], flat[i + dim + 1], dim > 2 ? flat[i + dim + 2] : 0);
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    return new THREE.LineSegments(g, new THREE.LineBasicMaterial(
        {color: colour, transparent: opacity < 1, opacity: opacity}));
  }
  function ball(p, radius, colour) {
    const mesh = new THREE.Mesh(unitSphere, new THREE.MeshLambertMaterial({color: colour}));
    mesh.position.copy(p);
    mesh.scale.setScalar(radius);
    return mesh;
  }
  function outlined(geometry, material, parent) {
    const mesh = new THREE.Mesh(geometry, material);
    mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 20),
        new THREE.LineBasicMaterial({color: 0x4a525c})));
    parent.add(mesh);
    return mesh;
  }
  function legend(items) {
    const list = document.getElementById('legend');
    if (!list) return;
    items.forEach(([colour, label]) => {
      const li = document.createElement('li');
      const sw = document.createElement('span');
      sw.className = 'swatch';
      sw.style.background = colour;
      li.appendChild(sw);
      li.appendChild(document.createTextNode(label));
      li.title = label;
      list.appendChild(li);
    });
  }

  const extent = new THREE.Box3();
  const frameCount = data.frames.length;
  let showFrame;      // (k) -> moves the animated robot or marker to frame k
  let subjectPoints;  // () -> [[centre, radius]] of what the test screenshot looks for

  if (robot) {
    // ---- a robot in its scene ----
    const obstacles = new THREE.MeshLambertMaterial({color: 0x9aa5b1, transparent: true,
      opacity: 0.45, depthWrite: false, side: THREE.DoubleSide});
    data.primitives.forEach((p) => {
      let g;
      if (p.type === 'box') {
        g = new THREE.BoxGeometry(p.dimensions[0], p.dimensions[1], p.dimensions[2]);
      } else if (p.type === 'cylinder') {
        g = new THREE.CylinderGeometry(p.dimensions[1], p.dimensions[1], p.dimensions[0], 32);
        g.rotateX(Math.PI / 2);  // MoveIt's cylinders stand along their local z
      } else {
        g = new THREE.SphereGeometry(p.dimensions[0], 24, 16);
      }
      const mesh = outlined(g, obstacles, scene);
      mesh.position.fromArray(p.position);
      mesh.quaternion.fromArray(p.quaternion);
    });
    const n = data.spheres.length;
    const colours = data.links.map((l) => new THREE.Color(l.colour));
    const m = new THREE.Matrix4(), q = new THREE.Quaternion(), s = new THREE.Vector3();
    const place = (mesh, frame, offset) => {
      for (let i = 0; i < n; ++i) {
        s.setScalar(data.spheres[i][1]);
        m.compose(v3(frame, 3 * i), q, s);
        mesh.setMatrixAt(offset + i, m);
      }
    };
    // The collision spheres at every waypoint, faint; the animated robot, solid.
    const ghosts = new THREE.InstancedMesh(unitSphere, new THREE.MeshLambertMaterial(
        {transparent: true, opacity: 0.16, depthWrite: false}), Math.max(1, n * data.waypoints.length));
    ghosts.count = n * data.waypoints.length;
    data.waypoints.forEach((f, w) => {
      place(ghosts, data.frames[f], w * n);
      for (let i = 0; i < n; ++i) ghosts.setColorAt(w * n + i, colours[data.spheres[i][0]]);
    });
    scene.add(ghosts);
    const current = new THREE.InstancedMesh(unitSphere, new THREE.MeshLambertMaterial(), Math.max(n, 1));
    current.count = n;
    for (let i = 0; i < n; ++i) current.setColorAt(i, colours[data.spheres[i][0]]);
    scene.add(current);
    const traceColours = ['#1f77b4', '#ff7f0e', '#17becf', '#bcbd22'];
    data.traces.forEach((t, a) => {
      const points = [];
      for (let i = 0; i + 2 < t.length; i += 3) points.push(v3(t, i));
      scene.add(tubes(chain(points), 0.004, traceColours[a % 4]));
    });
    extent.set(new THREE.Vector3().fromArray(data.extent.min), new THREE.Vector3().fromArray(data.extent.max));
    showFrame = (k) => {
      place(current, data.frames[k], 0);
      current.instanceMatrix.needsUpdate = true;
      current.computeBoundingSphere();
    };
    subjectPoints = () => data.spheres.map((sp, i) => [v3(data.frames[frame], 3 * i), sp[1]]);
    const toggle = document.getElementById('show-waypoints');
    if (toggle) toggle.addEventListener('change', () => { ghosts.visible = toggle.checked; render(); });
    legend(data.links.map((l) => [l.colour, l.name]).concat(
        data.arms.map((tip, a) => [traceColours[a % 4], 'end-effector trace: ' + tip])));
  } else {
    // ---- an abstract problem in R^2 or R^3 ----
    const dim = data.dimension;
    const lo = data.bounds.map((b) => b[0]), hi = data.bounds.map((b) => b[1]);
    const size = Math.max(...data.bounds.map((b) => b[1] - b[0]));
    extent.set(lift(lo), lift(hi));
    const flat = dim === 2 ? 0.02 * size : 0;  // R^2: boxes as slabs below the plane z = 0
    if (dim === 2) extent.min.z = -flat;
    const boundsBox = new THREE.Box3(lift(lo), lift(hi));
    if (dim === 2) boundsBox.max.z = 0;
    scene.add(new THREE.Box3Helper(boundsBox, 0x4a525c));
    const obstacles = new THREE.MeshLambertMaterial({color: 0x8c96a0, transparent: dim === 3,
      opacity: dim === 3 ? 0.5 : 1, depthWrite: dim !== 3});
    data.boxes.forEach((b) => {
      const w = b.widths, c = b.center;
      const mesh = outlined(new THREE.BoxGeometry(w[0], w[1], dim === 3 ? w[2] : flat), obstacles, scene);
      mesh.position.set(c[0], c[1], dim === 3 ? c[2] : -flat / 2);
    });
    const up = dim === 2 ? 0.001 * size : 0;
    const edges = [[data.forward, '#1f77b4', 0.75], [data.reverse, '#ff7f0e', 0.6], [data.other, '#7f7f7f', 0.6]];
    edges.forEach(([e, colour, opacity]) => {
      if (e.length === 0) return;
      const lines = lineSegments(e, dim, colour, opacity);
      lines.position.z = up;
      scene.add(lines);
    });
    const path = data.path.map(lift);
    path.forEach((p) => { p.z += 2 * up; });
    const r = 0.006 * size;
    if (path.length > 1) scene.add(tubes(chain(path), r, '#9467bd'));
    scene.add(ball(lift(data.start), 2.5 * r, '#2ca02c'));
    scene.add(ball(lift(data.goal), 2.5 * r, '#d62728'));
    const marker = ball(lift(data.start), 3 * r, '#9467bd');
    marker.visible = frameCount > 0;
    scene.add(marker);
    showFrame = (k) => {
      if (frameCount === 0) return;
      marker.position.copy(lift(data.frames[k]));
      marker.position.z += 2 * up;
    };
    subjectPoints = () => path.length > 0 ? path.map((p) => [p, r])
        : [[lift(data.start), 2.5 * r], [lift(data.goal), 2.5 * r]];
    legend([['#2ca02c', 'start'], ['#d62728', 'goal'], ['#9467bd', 'path'],
      ['#1f77b4', 'forward tree (' + data.forward.length / (2 * dim) + ' edges)'],
      ['#ff7f0e', 'reverse tree (' + data.reverse.length / (2 * dim) + ' edges)']].concat(
        data.other.length ? [['#7f7f7f', 'tree edges (' + data.other.length / (2 * dim) + ')']] : []));
  }

  // ---- orbit camera ----
  const home = {target: extent.getCenter(new THREE.Vector3()),
    distance: Math.max(extent.getSize(new THREE.Vector3()).length(), 1e-3) * 1.25,
    azimuth: robot || data.dimension === 3 ? -0.9 : -Math.PI / 2,
    elevation: robot || data.dimension === 3 ? 0.45 : 1.5};
  const orbit = Object.assign({}, home, {target: home.target.clone()});
  function placeCamera() {
    const ce = Math.cos(orbit.elevation);
    camera.position.set(orbit.target.x + orbit.distance * ce * Math.cos(orbit.azimuth),
        orbit.target.y + orbit.distance * ce * Math.sin(orbit.azimuth),
        orbit.target.z + orbit.distance * Math.sin(orbit.elevation));
    camera.near = orbit.distance / 1000;
    camera.far = orbit.distance * 100;
    camera.lookAt(orbit.target);
    camera.updateProjectionMatrix();
  }
  let drag = null;
  const canvas = renderer.domElement;
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('pointerdown', (e) => {
    drag = {x: e.clientX, y: e.clientY, pan: e.button === 2 || e.shiftKey};
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointerup', () => { drag = null; });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (drag.pan) {
      const scale = orbit.distance * 0.0015;
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 0);
      const upv = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 1);
      orbit.target.addScaledVector(right, -dx * scale).addScaledVector(upv, dy * scale);
    } else {
      orbit.azimuth -= dx * 0.008;
      orbit.elevation = Math.min(1.55, Math.max(-1.55, orbit.elevation + dy * 0.008));
    }
    placeCamera();
    render();
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    orbit.distance *= Math.exp(Math.max(-100, Math.min(100, e.deltaY)) * 0.002);
    placeCamera();
    render();
  }, {passive: false});
  canvas.addEventListener('dblclick', () => {
    Object.assign(orbit, home, {target: home.target.clone()});
    placeCamera();
    render();
  });

  // ---- animation: play/pause and the slider ----
  const slider = document.getElementById('frame');
  const label = document.getElementById('frame-label');
  const play = document.getElementById('play');
  slider.max = Math.max(0, frameCount - 1);
  let frame = 0;
  const requested = /[#&]frame=(\d+)/.exec(location.hash);
  let playing = frameCount > 1 && !requested;
  if (requested) frame = Math.min(Math.max(0, frameCount - 1), +requested[1]);
  const total = frameCount ? data.lengths[frameCount - 1] : 0;
  const seconds = 6;  // one pass along the path
  let clock = null;
  function setFrame(k) {
    frame = k;
    slider.value = String(k);
    if (frameCount) {
      label.textContent = 'frame ' + k + ' of ' + (frameCount - 1) + ', arc length ' +
          data.lengths[k].toFixed(3) + ' of ' + total.toFixed(3) + (robot ? ' rad' : '');
    } else {
      label.textContent = 'no path';
    }
    showFrame(k);
    body.setAttribute('data-frame', String(k));
  }
  function updatePlay() { play.textContent = playing ? 'Pause' : 'Play'; play.disabled = frameCount < 2; }
  play.addEventListener('click', () => {
    playing = !playing;
    clock = null;
    updatePlay();
    if (playing) requestAnimationFrame(tick);
  });
  slider.addEventListener('input', () => {
    playing = false;
    updatePlay();
    setFrame(+slider.value);
    render();
  });
  function tick(now) {
    if (!playing) return;
    if (clock === null) clock = now - (frame / Math.max(1, frameCount - 1)) * seconds * 1000;
    const t = ((now - clock) / (seconds * 1000)) % 1;
    setFrame(Math.min(frameCount - 1, Math.round(t * (frameCount - 1))));
    render();
    requestAnimationFrame(tick);
  }

  // ---- rendering ----
  function resize() {
    const w = Math.max(1, container.clientWidth), h = Math.max(1, container.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  function render() { renderer.render(scene, camera); }
  window.addEventListener('resize', () => { resize(); render(); });

  /** Page pixels of the subject (the robot's spheres or the path) in the current frame. */
  function subjectBox() {
    camera.updateMatrixWorld();
    const rect = canvas.getBoundingClientRect();
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    const upv = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    subjectPoints().forEach(([c, radius]) => {
      [[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1]].forEach(([a, b]) => {
        const p = c.clone().addScaledVector(right, a * radius).addScaledVector(upv, b * radius).project(camera);
        const x = rect.left + (p.x + 1) / 2 * rect.width, y = rect.top + (1 - p.y) / 2 * rect.height;
        x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
      });
    });
    const clamp = (v, lo, hi) => Math.round(Math.min(hi, Math.max(lo, v)));
    return [clamp(x0, rect.left, rect.right), clamp(y0, rect.top, rect.bottom),
      clamp(x1, rect.left, rect.right), clamp(y1, rect.top, rect.bottom)];
  }

  resize();
  placeCamera();
  setFrame(frame);
  updatePlay();
  render();
  body.setAttribute('data-subject-box', subjectBox().join(','));
  body.setAttribute('data-resources', String(performance.getEntriesByType('resource').length));
  body.setAttribute('data-status', 'ready');
  if (playing) requestAnimationFrame(tick);
})JS";

}  // namespace jitstar::view
