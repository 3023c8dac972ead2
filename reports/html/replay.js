// gaitsweep replay: one run in 3D. GAITSWEEP holds the model (every link's joint frame, axis and collision
// shapes), the terrain and the trace's frames. Link poses are recomputed here from the base pose and the
// joint angles, with the model's own frames, and checked against the simulated foot positions.
(function () {
  'use strict';
  const D = GAITSWEEP;
  const F = D.frames;
  const N = F.t.length;
  const body = document.body;
  const app = document.getElementById('app');

  // ---- kinematics: 4x4 row-major matrices as flat arrays ----
  function mat(R, p) {
    return [R[0], R[1], R[2], p[0], R[3], R[4], R[5], p[1], R[6], R[7], R[8], p[2], 0, 0, 0, 1];
  }
  function mul(A, B) {
    const C = new Array(16).fill(0);
    for (let i = 0; i < 4; ++i)
      for (let k = 0; k < 4; ++k) {
        let s = 0;
        for (let j = 0; j < 4; ++j) s += A[4 * i + j] * B[4 * j + k];
        C[4 * i + k] = s;
      }
    return C;
  }
  // Rotation by angle q about the unit axis a (Rodrigues).
  function axisAngle(a, q) {
    const c = Math.cos(q), s = Math.sin(q), v = 1 - c, x = a[0], y = a[1], z = a[2];
    return [c + x * x * v, x * y * v - z * s, x * z * v + y * s,
            y * x * v + z * s, c + y * y * v, y * z * v - x * s,
            z * x * v - y * s, z * y * v + x * s, c + z * z * v];
  }
  // R = Rz(yaw) Ry(pitch) Rx(roll), the simulation's roll-pitch-yaw.
  function rpyMatrix(r, p, y) {
    const cr = Math.cos(r), sr = Math.sin(r), cp = Math.cos(p), sp = Math.sin(p), cy = Math.cos(y), sy = Math.sin(y);
    return [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
            -sp, cp * sr, cp * cr];
  }
  const links = D.model.links;
  const jointOfLink = new Array(links.length).fill(-1);
  D.model.motor_links.forEach(function (link, j) { jointOfLink[link] = j; });
  const linkFrames = links.map(function (l) { return mat(l.rotation, l.origin); });
  const shapeFrames = links.map(function (l) {
    return l.shapes.map(function (s) { return mat(s.rotation, s.origin); });
  });

  // World pose of every link at frame i: parent * joint origin * rotation about the axis by q.
  function poses(i) {
    const b = F.base[i];
    const out = new Array(links.length);
    for (let k = 0; k < links.length; ++k) {
      const l = links[k];
      let T = l.parent < 0 ? mat(rpyMatrix(b[3], b[4], b[5]), [b[0], b[1], b[2]]) : mul(out[l.parent], linkFrames[k]);
      if (l.joint === 'revolute' && jointOfLink[k] >= 0) T = mul(T, mat(axisAngle(l.axis, F.q[i][jointOfLink[k]]), [0, 0, 0]));
      out[k] = T;
    }
    return out;
  }
  function footPositions(i) {
    const P = poses(i);
    return D.model.foot_links.map(function (link) {
      const sphere = links[link].shapes.findIndex(function (s) { return s.kind === 'sphere'; });
      const T = mul(P[link], shapeFrames[link][sphere]);
      return [T[3], T[7], T[11]];
    });
  }

  // ---- self-check: the page's kinematics against the simulated feet ----
  let maxFootError = null;
  if (F.feet) {
    maxFootError = 0;
    for (let i = 0; i < N; ++i) {
      const p = footPositions(i);
      for (let f = 0; f < 4; ++f)
        for (let a = 0; a < 3; ++a) maxFootError = Math.max(maxFootError, Math.abs(p[f][a] - F.feet[i][3 * f + a]));
    }
  }

  // ---- layout ----
  const meta = document.createElement('p');
  meta.className = 'meta';
  const shown = function (v) { return typeof v === 'number' && !Number.isInteger(v) ? v.toPrecision(3) : String(v); };
  meta.textContent = Object.keys(D.meta).map(function (k) { return k + ': ' + shown(D.meta[k]); }).join(' · ') +
    (maxFootError === null ? '' : ' · page kinematics vs simulated feet: ' + maxFootError.toExponential(2) + ' m');
  app.appendChild(meta);
  const view = document.createElement('div');
  view.id = 'view';
  app.appendChild(view);
  const controls = document.createElement('div');
  controls.className = 'controls';
  controls.innerHTML = '<button id="play">play</button> <input id="scrub" type="range" min="0" step="1"> ' +
    '<label>speed <select id="speed"><option>0.25</option><option>0.5</option><option selected>1</option>' +
    '<option>2</option><option>4</option><option>8</option></select></label> <span id="clock"></span>';
  app.appendChild(controls);
  const curves = document.createElement('canvas');
  curves.id = 'curves';
  app.appendChild(curves);
  const play = document.getElementById('play'), scrub = document.getElementById('scrub');
  const speed = document.getElementById('speed'), clock = document.getElementById('clock');
  scrub.max = String(N - 1);

  // ---- 3D scene (z up, as in the simulation) ----
  const width = Math.min(960, window.innerWidth - 32 || 960), height = 420;
  const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setSize(width, height);
  renderer.setClearColor(0xf4f6f8);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, width / height, 0.05, 200);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.7);
  sun.position.set(3, -4, 6);
  scene.add(sun);
  const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(60, 60), new THREE.MeshLambertMaterial({color: 0xaab4be}));
  ground.position.set(10, 0, 0);
  scene.add(ground);
  // A 0.5 m grid drawn on the ground plane (z up), so motion shows against it.
  const gridPoints = [];
  for (let v = -20; v <= 40; v += 0.5) gridPoints.push(v, -30, 0.001, v, 30, 0.001);
  for (let v = -30; v <= 30; v += 0.5) gridPoints.push(-20, v, 0.001, 40, v, 0.001);
  const gridGeometry = new THREE.BufferGeometry();
  gridGeometry.setAttribute('position', new THREE.Float32BufferAttribute(gridPoints, 3));
  scene.add(new THREE.LineSegments(gridGeometry, new THREE.LineBasicMaterial({color: 0x8a96a2})));
  const boxMaterial = new THREE.MeshLambertMaterial({color: 0xa48a6c});
  D.terrain.forEach(function (b) {
    const m = new THREE.Mesh(new THREE.BoxBufferGeometry(2 * b.half_extents[0], 2 * b.half_extents[1], 2 * b.half_extents[2]), boxMaterial);
    m.position.set(b.center[0], b.center[1], b.center[2]);
    m.rotation.set(b.rpy[0], b.rpy[1], b.rpy[2], 'ZYX');
    scene.add(m);
  });
  const linkMaterial = new THREE.MeshLambertMaterial({color: 0x3b6ea5});
  const footMaterial = new THREE.MeshLambertMaterial({color: 0x555555});
  const contactMaterial = new THREE.MeshLambertMaterial({color: 0xd62728});
  const meshes = [];  // {link, shape, mesh}
  const footMeshes = [];
  links.forEach(function (l, k) {
    l.shapes.forEach(function (s, si) {
      let g;
      if (s.kind === 'box') g = new THREE.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]);
      else if (s.kind === 'sphere') g = new THREE.SphereBufferGeometry(s.size[0], 16, 12);
      else { g = new THREE.CylinderBufferGeometry(s.size[0], s.size[0], s.size[1], 20); g.rotateX(Math.PI / 2); }  // URDF: along z
      const foot = D.model.foot_links.indexOf(k);
      const m = new THREE.Mesh(g, s.kind === 'sphere' && foot >= 0 ? footMaterial : linkMaterial);
      m.matrixAutoUpdate = false;
      scene.add(m);
      meshes.push({link: k, shape: si, mesh: m});
      if (s.kind === 'sphere' && foot >= 0) footMeshes[foot] = m;
    });
  });
  function setMatrix(m, T) {
    m.matrix.set(T[0], T[1], T[2], T[3], T[4], T[5], T[6], T[7], T[8], T[9], T[10], T[11], 0, 0, 0, 1);
    m.matrixWorldNeedsUpdate = true;
  }

  // ---- curves under the view: CPG x_i = r_i cos(theta_i) and roll/pitch, with the playhead ----
  const curveHeight = 220;
  curves.width = width;
  curves.height = curveHeight;
  const legColors = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728'];
  const background = document.createElement('canvas');
  background.width = width;
  background.height = curveHeight;
  (function drawCurves() {
    const g = background.getContext('2d');
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, width, curveHeight);
    const t0 = F.t[0], t1 = F.t[N - 1] > t0 ? F.t[N - 1] : t0 + 1;
    const X = function (t) { return 40 + (width - 50) * (t - t0) / (t1 - t0); };
    function panel(top, h, series, label, colors) {
      let lo = Infinity, hi = -Infinity;
      series.forEach(function (s) { s.forEach(function (v) { lo = Math.min(lo, v); hi = Math.max(hi, v); }); });
      if (!(hi > lo)) { lo -= 1; hi += 1; }
      const Y = function (v) { return top + h - (h - 8) * (v - lo) / (hi - lo) - 4; };
      g.strokeStyle = '#999';
      g.strokeRect(40, top, width - 50, h);
      g.fillStyle = '#333';
      g.font = '11px sans-serif';
      g.fillText(label, 44, top + 12);
      series.forEach(function (s, k) {
        g.strokeStyle = colors[k];
        g.beginPath();
        s.forEach(function (v, i) { if (i === 0) g.moveTo(X(F.t[i]), Y(v)); else g.lineTo(X(F.t[i]), Y(v)); });
        g.stroke();
      });
    }
    // A controller without oscillators (a policy) has no CPG curves.
    const cpg = !F.cpg ? [] : [0, 1, 2, 3].map(function (leg) {
      return F.cpg.map(function (row) { return row[2 * leg] * Math.cos(row[2 * leg + 1]); });
    });
    if (cpg.length) panel(4, 100, cpg, 'CPG x = r cos(theta): ' + D.legs.join(', '), legColors);
    const att = [3, 4].map(function (a) { return F.base.map(function (row) { return row[a]; }); });
    panel(112, 100, att, 'roll, pitch [rad]', ['#9467bd', '#8c564b']);
    body.dataset.series = String(cpg.length + att.length);
  })();
  const curveContext = curves.getContext('2d');

  // ---- playback ----
  let frame = 0, playing = false, last = null;
  function show(i) {
    frame = Math.max(0, Math.min(N - 1, i));
    const P = poses(frame);
    meshes.forEach(function (e) { setMatrix(e.mesh, mul(P[e.link], shapeFrames[e.link][e.shape])); });
    footMeshes.forEach(function (m, f) { m.material = F.contact[frame][f] > 0.5 ? contactMaterial : footMaterial; });
    const b = F.base[frame];
    camera.position.set(b[0] - 1.0, b[1] - 1.4, 0.9);
    camera.lookAt(b[0], b[1], 0.2);
    renderer.render(scene, camera);
    curveContext.drawImage(background, 0, 0);
    const x = 40 + (width - 50) * (F.t[frame] - F.t[0]) / Math.max(1e-9, F.t[N - 1] - F.t[0]);
    curveContext.strokeStyle = '#000';
    curveContext.beginPath();
    curveContext.moveTo(x, 0);
    curveContext.lineTo(x, curveHeight);
    curveContext.stroke();
    scrub.value = String(frame);
    clock.textContent = 't = ' + F.t[frame].toFixed(3) + ' s (frame ' + (frame + 1) + ' of ' + N + ')';
    body.dataset.frame = String(frame);
    if (frame === N - 1) body.dataset.lastFrameReached = 'true';
  }
  function tick() {
    if (!playing) return;
    const now = performance.now();
    const dt = last === null ? 0 : (now - last) / 1000;
    last = now;
    // Advance by simulated time: the next frame whose t passes the playhead.
    const target = F.t[frame] + dt * Number(speed.value);
    let i = frame;
    while (i < N - 1 && F.t[i + 1] <= target) ++i;
    show(i);
    if (frame === N - 1) { playing = false; play.textContent = 'play'; return; }
    setTimeout(tick, 16);  // timers, not requestAnimationFrame: they also run under headless virtual time
  }
  play.addEventListener('click', function () {
    if (frame === N - 1) show(0);
    playing = !playing;
    play.textContent = playing ? 'pause' : 'play';
    last = null;
    if (playing) tick();
  });
  scrub.addEventListener('input', function () { show(Number(scrub.value)); });

  show(0);
  // How much of the view is drawn: pixels that differ from the clear colour (a blank canvas gives 0).
  const gl = renderer.getContext();
  const pixels = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  let lit = 0;
  for (let p = 0; p < pixels.length; p += 4)
    if (Math.abs(pixels[p] - 0xf4) + Math.abs(pixels[p + 1] - 0xf6) + Math.abs(pixels[p + 2] - 0xf8) > 24) ++lit;
  body.dataset.frames = String(N);
  body.dataset.litPixels = String(lit);
  if (maxFootError !== null) body.dataset.maxFootError = String(maxFootError);
  body.dataset.ready = 'true';
  // file:///run.html#autoplay=8 plays at once at 8x (the browser test uses it).
  const m = /autoplay(?:=([0-9.]+))?/.exec(window.location.hash);
  if (m) {
    if (m[1]) { const o = document.createElement('option'); o.textContent = m[1]; speed.appendChild(o); speed.value = m[1]; }
    play.click();
  }
})();
