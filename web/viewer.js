// wearlab trial viewer: replays a trial trace (inlined as JSON) in 3-D with three.js (inlined as
// text and imported from a blob URL, so the page needs no network and no server), with
// synchronized plots drawn on 2-D canvases. docs/viewer.md describes the page's data.

const viewer = { ready: false, frames: 0, frame: 0, setFrame: null, error: null, timings_ms: {} };
window.wearlab = viewer;

function fail(error) {
  viewer.error = String(error && error.stack ? error.stack : error);
  const box = document.getElementById('error');
  box.hidden = false;
  box.textContent = 'wearlab viewer: ' + viewer.error;
  console.error('wearlab viewer:', error);
}

// a quantized trace column {min, step, data: base64 of little-endian uint16 levels}
function decodeColumn(column, frames) {
  const bytes = atob(column.data);
  if (bytes.length !== 2 * frames) throw new Error('trace column of ' + bytes.length / 2 + ' frames, expected ' + frames);
  const out = new Float64Array(frames);
  for (let i = 0; i < frames; ++i) {
    out[i] = column.min + column.step * (bytes.charCodeAt(2 * i) | (bytes.charCodeAt(2 * i + 1) << 8));
  }
  return out;
}

// blue - pale - red over t in [0, 1] (ColorBrewer RdYlBu, reversed)
const RAMP = [[0x2c, 0x7b, 0xb6], [0xab, 0xd9, 0xe9], [0xff, 0xff, 0xbf], [0xfd, 0xae, 0x61], [0xd7, 0x19, 0x1c]];
function rampRgb(t) {
  const x = Math.min(Math.max(t, 0), 1) * (RAMP.length - 1);
  const i = Math.min(Math.floor(x), RAMP.length - 2);
  const f = x - i;
  return RAMP[i].map((c, k) => (c + f * (RAMP[i + 1][k] - c)) / 255);
}

// one colour per servo: a hue per leg, lighter for the outer joints
const LEG_HUES = { LF: 210, RF: 0, LH: 120, RH: 280 };
function servoCss(name) {
  const hue = LEG_HUES[name.slice(3, 5)] ?? 30;
  const joint = Number(name.slice(5)) || 1;
  return 'hsl(' + hue + ', 70%, ' + (25 + 15 * joint) + '%)';
}

function findFrame(time, t) {
  let lo = 0;
  let hi = time.length - 1;
  if (t <= time[0]) return 0;
  if (t >= time[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (time[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

function formatLife(v) {
  return v === 0 ? '0' : v.toExponential(2);
}

async function main() {
  const data = JSON.parse(document.getElementById('wearlab-data').textContent);
  const threeText = document.getElementById('three-module').textContent;
  const threeUrl = URL.createObjectURL(new Blob([threeText], { type: 'text/javascript' }));
  viewer.timings_ms.script = performance.now();
  const THREE = await import(threeUrl);
  URL.revokeObjectURL(threeUrl);
  viewer.timings_ms.three = performance.now();

  const trace = data.trace;
  const n = trace.frames;
  const col = {};
  for (const [name, c] of Object.entries(trace.columns)) col[name] = decodeColumn(c, n);
  const servos = trace.servos;
  const time = col.time_s;
  viewer.frames = n;

  if (data.summary) {
    const s = data.summary;
    document.getElementById('summary').textContent =
      'speed ' + s.speed_cm_s.toFixed(2) + ' cm/s (noise-free ' + s.true_speed_cm_s.toFixed(2) + '), ' +
      s.laps_completed + ' laps, ended: ' + s.end_reason + ', distance ' + s.distance_m.toFixed(2) +
      ' m, robot life used ' + formatLife(s.life_used_max) + ', hottest winding ' + s.winding_peak_c.toFixed(1) + ' °C';
  } else {
    document.getElementById('summary').textContent =
      n + ' frames, ' + time[n - 1].toFixed(2) + ' s simulated';
  }

  // the scene: z up, as the trace's world frame
  const container = document.getElementById('view3d');
  viewer.timings_ms.decoded = performance.now();
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  viewer.timings_ms.renderer = performance.now();
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdde3e8);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  // ground, grid, boxes, gates
  const course = data.course;
  let minX = Infinity;
  let maxX = -Infinity;
  for (const x of [...col.base_x_m, ...course.boxes.map((b) => b.centre[0])]) {
    minX = Math.min(minX, x - 0.5);
    maxX = Math.max(maxX, x + 0.5);
  }
  const side = Math.ceil(maxX - minX) + 1;
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(side, side),
    new THREE.MeshStandardMaterial({ color: 0xc8c2b4, roughness: 1 }));
  ground.position.set(0.5 * (minX + maxX), 0, 0);
  scene.add(ground);
  const grid = new THREE.GridHelper(side, 10 * side, 0x8d8778, 0xaaa495);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(0.5 * (minX + maxX), 0, 0.0005);
  scene.add(grid);
  for (const b of course.boxes) {
    const box = new THREE.Mesh(new THREE.BoxGeometry(...b.size),
      new THREE.MeshStandardMaterial({ color: 0x8d6e63, roughness: 0.8 }));
    box.position.set(...b.centre);
    scene.add(box);
  }
  for (const g of course.gates) {
    const gate = new THREE.Mesh(new THREE.BoxGeometry(0.006, 2 * g.half_width, 0.002),
      new THREE.MeshBasicMaterial({ color: 0xff6f00 }));
    gate.position.set(g.x, 0, 0.001);
    scene.add(gate);
    for (const side of [-1, 1]) {
      const post = new THREE.Mesh(new THREE.CylinderGeometry(0.006, 0.006, 0.12, 12),
        new THREE.MeshStandardMaterial({ color: 0xff6f00 }));
      post.rotation.x = Math.PI / 2;
      post.position.set(g.x, side * g.half_width, 0.06);
      scene.add(post);
    }
  }

  // the body's path: all of it pale, the part walked so far strong
  const pathPoints = new Float32Array(3 * n);
  for (let i = 0; i < n; ++i) {
    pathPoints[3 * i] = col.base_x_m[i];
    pathPoints[3 * i + 1] = col.base_y_m[i];
    pathPoints[3 * i + 2] = 0.002;
  }
  const pathGeometry = new THREE.BufferGeometry();
  pathGeometry.setAttribute('position', new THREE.BufferAttribute(pathPoints, 3));
  scene.add(new THREE.Line(pathGeometry, new THREE.LineBasicMaterial({ color: 0x90a4ae })));
  const walkedGeometry = new THREE.BufferGeometry();
  walkedGeometry.setAttribute('position', new THREE.BufferAttribute(pathPoints, 3));
  const walked = new THREE.Line(walkedGeometry, new THREE.LineBasicMaterial({ color: 0x1565c0 }));
  walked.position.z = 0.001;
  scene.add(walked);

  // the robot: one group per link, joints as a frame (origin) and a moving child (angle)
  const robot = data.robot;
  const meshGeometries = robot.meshes.map((m) => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(m.v, (v) => v * 1e-5), 3));
    g.setIndex(m.t);
    g.computeVertexNormals();
    return g;
  });
  const baseColour = new THREE.Color(0xeceff1);
  const links = robot.links.map((link) => {
    const group = new THREE.Group();
    group.name = link.name;
    const material = new THREE.MeshStandardMaterial({ color: baseColour, roughness: 0.6, metalness: 0.05, flatShading: true });
    for (const v of link.visuals) {
      let geometry;
      if (v.mesh !== undefined) {
        geometry = meshGeometries[v.mesh];
      } else if (v.size) {
        geometry = new THREE.BoxGeometry(...v.size);
      } else if (v.l !== undefined) {
        geometry = new THREE.CylinderGeometry(v.r, v.r, v.l, 20);
        geometry.rotateX(Math.PI / 2);
      } else {
        geometry = new THREE.SphereGeometry(v.r, 16, 12);
      }
      const mesh = new THREE.Mesh(geometry, material);
      mesh.position.set(...v.xyz);
      mesh.quaternion.set(...v.quat);
      group.add(mesh);
    }
    return { group, material };
  });
  const root = new THREE.Group();
  root.add(links[robot.root].group);
  scene.add(root);
  const joints = robot.joints.map((j) => {
    const frame = new THREE.Group();
    frame.position.set(...j.xyz);
    frame.quaternion.set(...j.quat);
    const moving = new THREE.Group();
    frame.add(moving);
    moving.add(links[j.child].group);
    links[j.parent].group.add(frame);
    return { moving, type: j.type, axis: new THREE.Vector3(...j.axis), angle: col[j.name + '_q_rad'] ?? null, name: j.name };
  });
  const servoLinks = servos.map((s) => {
    const j = robot.joints.find((joint) => joint.name === s);
    return j ? links[j.child] : null;
  });
  const paws = ['LF', 'RF', 'LH', 'RH'].map((leg) => {
    const i = robot.links.findIndex((l) => l.name === 'paw' + leg);
    return { link: i >= 0 ? links[i] : null, contact: col['paw_' + leg + '_contact'] ?? null };
  });

  // servo colouring
  const quantity = {
    winding: servos.map((s) => col[s + '_winding_c']),
    life: trace.has_life_used ? servos.map((s) => col[s + '_life_used']) : null,
    torque: servos.map((s) => col[s + '_torque_nm']),
  };
  function rangeOf(series, fromZero) {
    let lo = fromZero ? 0 : Infinity;
    let hi = -Infinity;
    for (const a of series) for (const v of a) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
    return [lo, hi];
  }
  const ranges = {
    winding: rangeOf(quantity.winding, false),
    life: quantity.life ? rangeOf(quantity.life, true) : [0, 0],
    torque: rangeOf(quantity.torque, false),
  };
  const colourSelect = document.getElementById('colour');
  if (!quantity.life) colourSelect.querySelector('option[value=life]').disabled = true;
  function showScale() {
    const mode = colourSelect.value;
    const scale = document.getElementById('scale');
    scale.hidden = mode === 'none';
    const [lo, hi] = ranges[mode] ?? [0, 0];
    document.getElementById('scale-low').textContent = mode === 'life' ? formatLife(lo) : lo.toFixed(1) + ' °C';
    document.getElementById('scale-high').textContent = mode === 'life' ? formatLife(hi) : hi.toFixed(1) + ' °C';
  }

  // camera: follows the body; drag turns it, the wheel zooms
  const orbit = { azimuth: -2.1, elevation: 0.45, distance: 0.9 };
  let dragging = null;
  container.addEventListener('pointerdown', (e) => { dragging = { x: e.clientX, y: e.clientY }; container.setPointerCapture(e.pointerId); });
  container.addEventListener('pointerup', () => { dragging = null; });
  container.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    orbit.azimuth -= 0.01 * (e.clientX - dragging.x);
    orbit.elevation = Math.min(1.5, Math.max(0.05, orbit.elevation + 0.01 * (e.clientY - dragging.y)));
    dragging = { x: e.clientX, y: e.clientY };
    dirty = true;
  });
  container.addEventListener('wheel', (e) => {
    e.preventDefault();
    orbit.distance = Math.min(6, Math.max(0.2, orbit.distance * Math.exp(0.001 * e.deltaY)));
    dirty = true;
  }, { passive: false });

  // plots: each drawn once onto an offscreen canvas, the cursor on top every frame
  const plotCanvases = Array.from(document.querySelectorAll('#plots canvas'));
  const plots = plotCanvases.map((canvas) => ({ canvas, kind: canvas.dataset.plot, base: null }));
  const margin = { left: 58, right: 8, top: 6, bottom: 18 };
  function drawPlotBase(plot) {
    const ratio = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(plot.canvas.clientWidth * ratio));
    const h = Math.max(1, Math.round(plot.canvas.clientHeight * ratio));
    plot.canvas.width = w;
    plot.canvas.height = h;
    const base = document.createElement('canvas');
    base.width = w;
    base.height = h;
    const ctx = base.getContext('2d');
    ctx.scale(ratio, ratio);
    const cw = w / ratio;
    const ch = h / ratio;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, cw, ch);
    const series = quantity[plot.kind];
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#546e7a';
    if (!series) {
      ctx.fillText('this trace has no life-used columns (written before they were added)', margin.left, ch / 2);
      plot.base = base;
      return;
    }
    const [lo0, hi0] = ranges[plot.kind];
    const lo = lo0;
    const hi = hi0 > lo0 ? hi0 : lo0 + 1;
    const t0 = time[0];
    const t1 = time[n - 1] > t0 ? time[n - 1] : t0 + 1;
    plot.x = (t) => margin.left + (cw - margin.left - margin.right) * (t - t0) / (t1 - t0);
    plot.t = (x) => t0 + (x - margin.left) / (cw - margin.left - margin.right) * (t1 - t0);
    const y = (v) => ch - margin.bottom - (ch - margin.top - margin.bottom) * (v - lo) / (hi - lo);
    ctx.strokeStyle = '#cfd8dc';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(margin.left, margin.top);
    ctx.lineTo(margin.left, ch - margin.bottom);
    ctx.lineTo(cw - margin.right, ch - margin.bottom);
    ctx.stroke();
    const label = (v) => (plot.kind === 'life' ? formatLife(v) : v.toFixed(plot.kind === 'torque' ? 2 : 1));
    ctx.textAlign = 'right';
    ctx.fillText(label(hi), margin.left - 4, margin.top + 8);
    ctx.fillText(label(lo), margin.left - 4, ch - margin.bottom);
    ctx.textAlign = 'center';
    for (let s = 0; s <= Math.floor(t1); s += Math.max(1, Math.round((t1 - t0) / 10))) {
      if (s < t0) continue;
      ctx.fillText(s + ' s', plot.x(s), ch - 4);
    }
    const step = Math.max(1, Math.floor(n / (cw - margin.left - margin.right) / 2));
    series.forEach((values, s) => {
      ctx.strokeStyle = servoCss(servos[s]);
      ctx.lineWidth = 1;
      ctx.beginPath();
      for (let i = 0; i < n; i += step) {
        if (i === 0) ctx.moveTo(plot.x(time[i]), y(values[i])); else ctx.lineTo(plot.x(time[i]), y(values[i]));
      }
      ctx.stroke();
    });
    plot.base = base;
  }
  function drawPlotCursor(plot) {
    const ctx = plot.canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(plot.base, 0, 0);
    if (!plot.x) return;
    const ratio = window.devicePixelRatio || 1;
    const x = plot.x(time[viewer.frame]) * ratio;
    ctx.strokeStyle = '#000';
    ctx.lineWidth = ratio;
    ctx.beginPath();
    ctx.moveTo(x, 0);
    ctx.lineTo(x, plot.canvas.height);
    ctx.stroke();
  }
  for (const plot of plots) {
    let seeking = false;
    const seek = (e) => {
      if (!plot.t) return;
      const rect = plot.canvas.getBoundingClientRect();
      setFrame(findFrame(time, plot.t(e.clientX - rect.left)));
      playing = false;
      updatePlayButton();
    };
    plot.canvas.addEventListener('pointerdown', (e) => { seeking = true; seek(e); });
    plot.canvas.addEventListener('pointermove', (e) => { if (seeking) seek(e); });
    window.addEventListener('pointerup', () => { seeking = false; });
  }
  const legend = document.getElementById('legend');
  for (const s of servos) {
    const item = document.createElement('span');
    item.textContent = s;
    item.style.setProperty('--c', servoCss(s));
    legend.appendChild(item);
  }

  // state and controls
  const scrubber = document.getElementById('scrubber');
  scrubber.max = String(n - 1);
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  const clock = document.getElementById('clock');
  let playing = false;
  let simTime = time[0];
  let dirty = true;
  function updatePlayButton() { playButton.textContent = playing ? 'Pause' : 'Play'; }
  function setFrame(i) {
    viewer.frame = Math.min(Math.max(0, Math.round(i)), n - 1);
    simTime = time[viewer.frame];
    dirty = true;
  }
  viewer.setFrame = (i) => { setFrame(i); render(); };
  playButton.addEventListener('click', () => {
    if (!playing && viewer.frame === n - 1) setFrame(0);
    playing = !playing;
    updatePlayButton();
  });
  scrubber.addEventListener('input', () => { playing = false; updatePlayButton(); setFrame(Number(scrubber.value)); render(); });
  colourSelect.addEventListener('change', () => { showScale(); dirty = true; });
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT') return;
    if (e.key === ' ') { e.preventDefault(); playButton.click(); }
    if (e.key === 'ArrowRight') setFrame(viewer.frame + 1);
    if (e.key === 'ArrowLeft') setFrame(viewer.frame - 1);
  });

  function pose(i) {
    root.position.set(col.base_x_m[i], col.base_y_m[i], col.base_z_m[i]);
    root.quaternion.set(col.base_qx[i], col.base_qy[i], col.base_qz[i], col.base_qw[i]).normalize();
    for (const j of joints) {
      if (!j.angle) continue;
      if (j.type === 'prismatic') {
        j.moving.position.copy(j.axis).multiplyScalar(j.angle[i]);
      } else {
        j.moving.quaternion.setFromAxisAngle(j.axis, j.angle[i]);
      }
    }
    const mode = colourSelect.value;
    const series = quantity[mode];
    const [lo, hi] = ranges[mode] ?? [0, 0];
    servoLinks.forEach((link, s) => {
      if (!link) return;
      if (mode === 'none' || !series) {
        link.material.color.copy(baseColour);
      } else {
        link.material.color.setRGB(...rampRgb(hi > lo ? (series[s][i] - lo) / (hi - lo) : 0));
      }
    });
    for (const paw of paws) {
      if (paw.link && paw.contact) paw.link.material.color.set(paw.contact[i] > 0.5 ? 0x2e7d32 : 0x37474f);
    }
    walkedGeometry.setDrawRange(0, i + 1);
  }

  function resize() {
    const w = container.clientWidth;
    const h = container.clientHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + 'px';
    renderer.domElement.style.height = h + 'px';
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    for (const plot of plots) drawPlotBase(plot);
    dirty = true;
  }

  function render() {
    const i = viewer.frame;
    pose(i);
    const target = new THREE.Vector3(col.base_x_m[i], col.base_y_m[i], 0.08);
    camera.position.set(
      target.x + orbit.distance * Math.cos(orbit.elevation) * Math.cos(orbit.azimuth),
      target.y + orbit.distance * Math.cos(orbit.elevation) * Math.sin(orbit.azimuth),
      target.z + orbit.distance * Math.sin(orbit.elevation));
    camera.lookAt(target);
    renderer.render(scene, camera);
    for (const plot of plots) drawPlotCursor(plot);
    scrubber.value = String(i);
    clock.textContent = 't = ' + time[i].toFixed(3) + ' s  (frame ' + (i + 1) + ' / ' + n + ')';
    dirty = false;
  }

  let last = null;
  function tick(now) {
    if (playing && last !== null) {
      simTime += Number(speedSelect.value) * (now - last) / 1000;
      if (simTime >= time[n - 1]) {
        simTime = time[n - 1];
        playing = false;
        updatePlayButton();
      }
      viewer.frame = findFrame(time, simTime);
      dirty = true;
    }
    last = now;
    if (dirty) render();
    requestAnimationFrame(tick);
  }

  window.addEventListener('resize', resize);
  viewer.timings_ms.built = performance.now();
  showScale();
  resize();
  viewer.timings_ms.scene = performance.now();
  render();
  viewer.timings_ms.first_frame = performance.now();
  viewer.ready = true;
  document.body.dataset.ready = 'true';
  requestAnimationFrame(tick);
}

main().catch(fail);
