// The replay page's scene, controls and plots. Its data (the run's robots,
// poses and leg forces, decimated by gsp) is the JSON block #gsp-data; the
// joints are computed here from the poses in double precision, and written
// into #gsp-check for the browser test (tests/replay_browser_test.py).
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('gsp-data').textContent);
  const S = data.samples;
  const N = S.t.length;
  const deck = data.mounting === 'deck';

  // ---- Poses and frames: R = Rx(alpha) Ry(beta) Rz(gamma), row-major (docs/model.md).
  function rotation(a, b, g) {
    const ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b), cg = Math.cos(g), sg = Math.sin(g);
    return [cb * cg, -cb * sg, sb,
      sa * sb * cg + ca * sg, -sa * sb * sg + ca * cg, -sa * cb,
      -ca * sb * cg + sa * sg, ca * sb * sg + sa * cg, ca * cb];
  }
  function poseFrame(p) { return { R: rotation(p[3], p[4], p[5]), t: [p[0], p[1], p[2]] }; }
  function apply(T, v) {
    const R = T.R;
    return [R[0] * v[0] + R[1] * v[1] + R[2] * v[2] + T.t[0],
      R[3] * v[0] + R[4] * v[1] + R[5] * v[2] + T.t[1],
      R[6] * v[0] + R[7] * v[1] + R[8] * v[2] + T.t[2]];
  }
  function compose(A, B) {  // (R_a, t_a) * (R_b, t_b) = (R_a R_b, t_a + R_a t_b)
    const R = new Array(9);
    for (let i = 0; i < 3; ++i)
      for (let j = 0; j < 3; ++j)
        R[3 * i + j] = A.R[3 * i] * B.R[j] + A.R[3 * i + 1] * B.R[3 + j] + A.R[3 * i + 2] * B.R[6 + j];
    return { R: R, t: apply(A, B.t) };
  }
  const world = { R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [0, 0, 0] };
  const mount = { R: data.mount.R, t: data.mount.t };

  // The sample at or before t, and whether t is that sample's time.
  function sampleAt(t) {
    let lo = 0, hi = N - 1;
    if (t <= S.t[0]) return { k: 0, f: 0 };
    if (t >= S.t[hi]) return { k: hi, f: 0 };
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (S.t[mid] <= t) lo = mid; else hi = mid;
    }
    const f = (t - S.t[lo]) / (S.t[lo + 1] - S.t[lo]);
    return { k: lo, f: f < 1e-9 ? 0 : f };
  }
  // A pose column (6 per sample) at sample k, or between k and k + 1 by f
  // (linear in each coordinate: display only; a sample's time gives the sample).
  function pose(column, at) {
    const p = new Array(6), a = 6 * at.k;
    for (let i = 0; i < 6; ++i)
      p[i] = at.f === 0 ? column[a + i] : column[a + i] + at.f * (column[a + 6 + i] - column[a + i]);
    return p;
  }
  function forces(at) {
    const U = new Array(12), a = 12 * (at.f < 0.5 ? at.k : at.k + 1);
    for (let i = 0; i < 12; ++i) U[i] = S.U[a + i];
    return U;
  }

  // Each stage's base frame and plate frame in the world at `at`, and its legs' joints.
  function frames(at) {
    const T1 = poseFrame(pose(S.p1, at));  // plate 1, or on the deck the ship frame
    const T2 = poseFrame(pose(S.p2, at));  // plate 2 in the world
    const out = [];
    if (!deck) out.push({ stage: 1, base: world, plate: T1 });
    out.push({ stage: 2, base: compose(T1, mount), plate: T2 });
    return { ship: T1, stages: out };
  }
  function joints(f) {
    return f.stages.map(function (s) {
      const robot = data.stages[s.stage - 1];
      const legs = [];
      for (let i = 0; i < 6; ++i) {
        const b = apply(s.base, robot.base[i]), a = apply(s.plate, robot.plate[i]);
        legs.push({ base: b, top: a, length: Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) });
      }
      return { stage: s.stage, robot: robot.name, legs: legs };
    });
  }

  // ---- Each leg's stroke use over the run, for the plot (from the same joints).
  const stageList = deck ? [2] : [1, 2];
  const strokeUse = stageList.map(function () { return []; });
  for (let k = 0; k < N; ++k) {
    const J = joints(frames({ k: k, f: 0 }));
    J.forEach(function (s, si) {
      const r = data.stages[s.stage - 1];
      s.legs.forEach(function (l, i) {
        if (!strokeUse[si][i]) strokeUse[si][i] = new Float32Array(N);
        strokeUse[si][i][k] = (l.length - r.leg_min) / (r.leg_max - r.leg_min);
      });
    });
  }
  let maxForce = [0, 0];
  for (let k = 0; k < N; ++k)
    for (let i = 0; i < 12; ++i) maxForce[i < 6 ? 0 : 1] = Math.max(maxForce[i < 6 ? 0 : 1], Math.abs(S.U[12 * k + i]));

  // ---- Colours: green in mid-stroke (or no force), yellow towards the ends, red at the limits the run checked.
  function ramp(x) {  // x = 0 .. 1 (1: at the limit)
    x = Math.max(0, x);
    if (x >= 1) return [0.86, 0.1, 0.1];
    if (x < 0.7) { const s = x / 0.7; return [0.2 + 0.7 * s, 0.7, 0.3 - 0.1 * s]; }
    const s = (x - 0.7) / 0.3;
    return [0.9 + 0.05 * s, 0.7 - 0.35 * s, 0.2 - 0.1 * s];
  }
  function legLevel(mode, robot, stage, length, U) {
    if (mode === 'force') {
      const limit = robot.force_limit !== null ? robot.force_limit : maxForce[stage - 1] / 0.95;
      return limit > 0 ? Math.abs(U) / limit : 0;
    }
    const u = (length - robot.leg_min) / (robot.leg_max - robot.leg_min);
    return Math.abs(2 * u - 1);
  }

  // ---- The time, the controls and the caption.
  const slider = document.getElementById('slider');
  const playButton = document.getElementById('play');
  const speedSelect = document.getElementById('speed');
  const colourSelect = document.getElementById('colour');
  const cameraSelect = document.getElementById('camera');
  const caption = document.getElementById('caption');
  slider.max = String(N - 1);
  const t0 = S.t[0], t1 = S.t[N - 1];
  let time = t0, playing = false;

  // The URL's #t=12.5&colour=force&view=ship&speed=2&zoom=2.
  function readHash() {
    const h = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      const i = kv.indexOf('=');
      if (kv) h[i < 0 ? kv : kv.slice(0, i)] = i < 0 ? '' : decodeURIComponent(kv.slice(i + 1));
    });
    if (h.t !== undefined && isFinite(Number(h.t))) time = Math.min(t1, Math.max(t0, Number(h.t)));
    return h;
  }
  let hash = readHash();
  if (hash.colour === 'force') colourSelect.value = 'force';
  if (hash.view === 'ship') cameraSelect.value = 'ship';
  if (hash.speed && speedSelect.querySelector('option[value="' + hash.speed + '"]')) speedSelect.value = hash.speed;

  function captionText(at, J) {
    const e2 = S.e2p[at.k], a2 = S.e2a[at.k];
    return 't = ' + time.toFixed(2) + ' s of ' + t1.toFixed(2) + ' s    ' + data.title + ': ' + data.outcome + '\n' +
      data.setting + '\n' +
      'plate 2 from its goal: ' + (e2 >= 1e-3 ? (1e3 * e2).toPrecision(3) + ' mm, ' : (1e6 * e2).toPrecision(3) + ' um, ') + (a2 * 180 / Math.PI).toPrecision(3) +
      ' deg    legs: ' + J.map(function (s) {
        const r = data.stages[s.stage - 1];
        let worst = 0;
        s.legs.forEach(function (l) { worst = Math.max(worst, legLevel('stroke', r, s.stage, l.length, 0)); });
        return s.robot + ' ' + (100 * worst).toFixed(0) + ' % of half-stroke';
      }).join(', ');
  }

  // ---- The scene (three.js); without WebGL the plots and the check still work.
  let view = null;
  try { view = makeScene(); } catch (e) {
    document.getElementById('nowebgl').hidden = false;
    console.warn('replay: no WebGL (' + e.message + ')');
  }

  function makeScene() {
    const container = document.getElementById('view');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xf4f6f8);
    container.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.add(new THREE.HemisphereLight(0xffffff, 0x808890, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    sun.position.set(3, -4, 6);
    scene.add(sun);
    const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 5000);
    camera.up.set(0, 0, 1);

    function setMatrix(obj, T) {
      obj.matrixAutoUpdate = false;
      const R = T.R;
      obj.matrix.set(R[0], R[1], R[2], T.t[0], R[3], R[4], R[5], T.t[1], R[6], R[7], R[8], T.t[2], 0, 0, 0, 1);
    }
    function lineLoop(points, colour, opacity) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute([].concat.apply([], points), 3));
      const m = new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity: opacity });
      return new THREE.LineLoop(g, m);
    }
    // A hexagon through six joints (in angle order about the frame's z axis), filled and outlined.
    function hexagon(points, colour, opacity) {
      const order = points.map(function (p, i) { return i; })
        .sort(function (i, j) { return Math.atan2(points[i][1], points[i][0]) - Math.atan2(points[j][1], points[j][0]); });
      const ring = order.map(function (i) { return points[i]; });
      const group = new THREE.Group();
      const cz = ring.reduce(function (s, p) { return s + p[2]; }, 0) / 6;
      const pos = [];
      for (let i = 0; i < 6; ++i) {
        const a = ring[i], b = ring[(i + 1) % 6];
        pos.push(0, 0, cz, a[0], a[1], a[2], b[0], b[1], b[2]);
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
      g.computeVertexNormals();
      group.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: colour, side: THREE.DoubleSide,
        transparent: opacity < 1, opacity: opacity, depthWrite: opacity >= 1 })));
      group.add(lineLoop(ring, 0x303840, Math.min(1, opacity + 0.3)));
      return group;
    }
    function axes(size) { return new THREE.AxesHelper(size); }

    const stages = stageList.map(function (stage) {
      const r = data.stages[stage - 1];
      const radius = Math.max.apply(null, r.base.map(function (b) { return Math.hypot(b[0], b[1]); }));
      const base = hexagon(r.base, 0x9aa4ae, 1);
      const plate = hexagon(r.plate, stage === 1 ? 0x4f7db0 : 0xc08a3e, 1);
      plate.add(axes(radius * 0.5));
      scene.add(base); scene.add(plate);
      const housing = [], rods = [];
      const rh = radius * 0.045;
      for (let i = 0; i < 6; ++i) {
        const h = new THREE.Mesh(new THREE.CylinderBufferGeometry(rh, rh, 1, 12),
          new THREE.MeshLambertMaterial({ color: 0x33aa55 }));
        const rod = new THREE.Mesh(new THREE.CylinderBufferGeometry(rh * 0.5, rh * 0.5, 1, 10),
          new THREE.MeshLambertMaterial({ color: 0xd8dde2 }));
        scene.add(h); scene.add(rod);
        housing.push(h); rods.push(rod);
      }
      return { stage: stage, robot: r, radius: radius, base: base, plate: plate, housing: housing, rods: rods };
    });

    // Plate 2's goal as a ghost.
    const goal = hexagon(data.stages[1].plate, 0x2a9d8f, 0.25);
    goal.add(axes(stages[stages.length - 1].radius * 0.7));
    setMatrix(goal, poseFrame(data.goal2));
    scene.add(goal);

    // The ship: in the lab its motion at full scale as a frame beside the
    // E1500 (plate 1 follows it scaled); on the deck its hull outline.
    let ship = null, shipOffset = null;
    const r1 = stages[0].radius;
    if (!deck) {
      ship = new THREE.Group();
      ship.add(axes(r1 * 0.8));
      const L = r1 * 1.6, B = r1 * 0.7;
      ship.add(lineLoop([[-L / 2, -B / 2, 0], [L / 4, -B / 2, 0], [L / 2, 0, 0], [L / 4, B / 2, 0], [-L / 2, B / 2, 0]],
        0x1d3557, 1));
      shipOffset = [0, -3.2 * r1, data.home1[2]];
      scene.add(ship);
    } else if (data.ship) {
      ship = new THREE.Group();
      const L = data.ship.length, B = data.ship.beam;
      const outline = function (z) {
        return [[-L / 2, -B / 2, z], [0.3 * L, -B / 2, z], [L / 2, 0, z], [0.3 * L, B / 2, z], [-L / 2, B / 2, z]];
      };
      // The hull's outline at the waterline and at the stack's deck.
      ship.add(lineLoop(outline(0), 0x1d3557, 1));
      ship.add(lineLoop(outline(data.mount.t[2]), 0x1d3557, 0.8));
      for (const corner of outline(0))
        ship.add(lineLoop([corner, [corner[0], corner[1], data.mount.t[2]]], 0x1d3557, 0.5));
      ship.add(axes(Math.max(2, B / 4)));
      // The deck about the stack's base, as a grid moving with the ship.
      const lever = data.mount.t;
      const deckGrid = new THREE.GridHelper(B, Math.round(B), 0x7a8894, 0xc4ccd4);
      deckGrid.rotation.x = Math.PI / 2;
      deckGrid.position.set(lever[0], lever[1], lever[2]);
      ship.add(deckGrid);
      // Posts from the waterline to the stack's deck, at the stack's side.
      ship.add(lineLoop([[lever[0], lever[1], 0], [lever[0], lever[1], lever[2]]], 0x1d3557, 0.5));
      scene.add(ship);
    }
    let sea = null;
    if (deck) {
      scene.add(new THREE.Mesh(new THREE.PlaneBufferGeometry(4000, 4000),
        new THREE.MeshBasicMaterial({ color: 0x8fb8d8, transparent: true, opacity: 0.12, depthWrite: false })));
      if (data.sea.length) sea = makeSea();
    } else {
      const grid = new THREE.GridHelper(8 * r1, 16, 0xb0b8c0, 0xd0d6dc);
      grid.rotation.x = Math.PI / 2;
      scene.add(grid);
    }

    // The sea surface about the ship from the run's wave components
    // (replay_scene.h), in the ship's mean frame; its heights each frame.
    function makeSea() {
      const size = data.ship ? 1.6 * data.ship.length : 200, n = 24;  // 625 heights of 200 waves a frame
      const geometry = new THREE.PlaneBufferGeometry(size, size, n, n);
      const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ color: 0x5d8fb8, transparent: true,
        opacity: 0.55, side: THREE.DoubleSide, depthWrite: false }));
      scene.add(mesh);
      const waves = data.sea.map(function (w) {
        return { a: w[0], kx: w[1] * Math.cos(w[2]), ky: w[1] * Math.sin(w[2]), phase: w[3], we: w[4] };
      });
      const position = geometry.attributes.position;
      const toggle = document.getElementById('sea');
      document.getElementById('sea-toggle').hidden = false;
      if (hash.sea === '0') toggle.checked = false;
      toggle.addEventListener('change', function () { draw(); });
      return function (t) {
        mesh.visible = toggle.checked;
        if (!mesh.visible) return;
        for (let i = 0; i < position.count; ++i) {
          const x = position.getX(i), y = position.getY(i);
          let z = 0;
          for (const w of waves) z += w.a * Math.cos(w.we * t + w.phase - w.kx * x - w.ky * y);
          position.setZ(i, z);
        }
        position.needsUpdate = true;
        geometry.computeVertexNormals();
      };
    }

    // The camera about a target: drag turns it, the wheel zooms.
    const orbit = { azimuth: -0.95, elevation: 0.32, distance: 1, target: new THREE.Vector3() };
    function frameView() {
      const s = stages[stages.length - 1];
      if (cameraSelect.value === 'ship' && deck && data.ship) {
        orbit.target.set(0, 0, 0);
        orbit.distance = 1.15 * data.ship.length;
        orbit.elevation = 0.45;
      } else if (deck) {
        orbit.elevation = 0.32;
        const b = apply(mount, [0, 0, 0]);
        orbit.target.set(b[0], b[1], b[2] + 0.6 * data.goal2[2] - 0.6 * b[2]);
        orbit.distance = 9 * s.radius;
      } else {
        orbit.target.set(0, shipOffset[1] / 2.4, 0.45 * data.goal2[2]);
        orbit.distance = cameraSelect.value === 'ship' ? 9 * r1 : 6.2 * r1;
      }
    }
    function placeCamera() {
      const ce = Math.cos(orbit.elevation);
      camera.position.set(orbit.target.x + orbit.distance * ce * Math.cos(orbit.azimuth),
        orbit.target.y + orbit.distance * ce * Math.sin(orbit.azimuth),
        orbit.target.z + orbit.distance * Math.sin(orbit.elevation));
      camera.lookAt(orbit.target);
    }
    frameView();
    // #zoom=2: the camera twice as far (for a picture with more of the ship).
    if (Number(hash.zoom) > 0) orbit.distance *= Number(hash.zoom);
    cameraSelect.addEventListener('change', function () { frameView(); draw(); });
    let drag = null;
    renderer.domElement.addEventListener('pointerdown', function (e) { drag = [e.clientX, e.clientY]; });
    window.addEventListener('pointerup', function () { drag = null; });
    window.addEventListener('pointermove', function (e) {
      if (!drag) return;
      orbit.azimuth -= 0.008 * (e.clientX - drag[0]);
      orbit.elevation = Math.max(-1.4, Math.min(1.5, orbit.elevation + 0.008 * (e.clientY - drag[1])));
      drag = [e.clientX, e.clientY];
      draw();
    });
    renderer.domElement.addEventListener('wheel', function (e) {
      e.preventDefault();
      orbit.distance *= Math.exp(0.001 * e.deltaY);
      draw();
    }, { passive: false });

    function resize() {
      const w = container.clientWidth, h = container.clientHeight;
      renderer.setSize(w, h);
      camera.aspect = w / Math.max(1, h);
      camera.updateProjectionMatrix();
    }
    window.addEventListener('resize', function () { resize(); draw(); });
    resize();

    const yAxis = new THREE.Vector3(0, 1, 0);
    function placeLeg(mesh, from, to, length) {
      const d = new THREE.Vector3(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
      const n = d.length();
      mesh.position.set(from[0] + d.x / n * length / 2, from[1] + d.y / n * length / 2, from[2] + d.z / n * length / 2);
      mesh.quaternion.setFromUnitVectors(yAxis, d.divideScalar(n));
      mesh.scale.set(1, length, 1);
    }

    return function render(f, J, U) {
      const mode = colourSelect.value;
      const size = renderer.getSize(new THREE.Vector2());
      if (size.x !== container.clientWidth || size.y !== container.clientHeight) resize();
      J.forEach(function (s, si) {
        const st = stages[si];
        setMatrix(st.base, s.stage === 1 ? world : f.stages[si].base);
        setMatrix(st.plate, f.stages[si].plate);
        s.legs.forEach(function (l, i) {
          // The cylinder keeps its length from the base joint; the piston
          // spans the rest, so its extension shows.
          const housing = 0.55 * st.robot.leg_min;
          placeLeg(st.housing[i], l.base, l.top, housing);
          placeLeg(st.rods[i], l.top, l.base, Math.max(0.01, l.length - 0.9 * housing));
          const c = ramp(legLevel(mode, st.robot, s.stage, l.length, U[6 * (s.stage - 1) + i]));
          st.housing[i].material.color.setRGB(c[0], c[1], c[2]);
        });
      });
      if (ship && !deck) {
        // The ship's motion at full scale: plate 1's reference without its scales.
        const p = pose(S.p1_ref, at_);
        const xi = [0, 1, 2, 3, 4, 5].map(function (i) {
          return (p[i] - data.home1[i]) / (i < 3 ? data.scale[0] : data.scale[1]);
        });
        const T = poseFrame(xi);
        T.t = [T.t[0] + shipOffset[0], T.t[1] + shipOffset[1], T.t[2] + shipOffset[2]];
        setMatrix(ship, T);
      } else if (ship) {
        setMatrix(ship, f.ship);
      }
      if (sea) sea(time);
      placeCamera();
      renderer.render(scene, camera);
    };
  }

  // ---- The plots: plate 2's error and each leg's stroke use over the run, a cursor at the time.
  const plot = document.getElementById('plot');
  const pctx = plot.getContext('2d');
  const background = document.createElement('canvas');
  function drawPlots() {
    const w = plot.clientWidth || 960, h = plot.clientHeight || 170;
    plot.width = w; plot.height = h;
    background.width = w; background.height = h;
    const g = background.getContext('2d');
    g.fillStyle = '#ffffff'; g.fillRect(0, 0, w, h);
    g.font = '11px sans-serif';
    const half = w / 2, pad = 34;
    function frameBox(x0, title, ymax, unit) {
      g.strokeStyle = '#98a2ac'; g.strokeRect(x0 + pad, 14, half - pad - 8, h - 30);
      g.fillStyle = '#1c2630'; g.fillText(title, x0 + pad, 11);
      g.fillText(ymax + unit, x0 + 2, 22); g.fillText('0', x0 + 2, h - 16);
      g.fillText(t0.toFixed(0) + ' s', x0 + pad, h - 3); g.fillText(t1.toFixed(0) + ' s', x0 + half - 40, h - 3);
    }
    function curve(x0, values, scale, colour) {
      g.strokeStyle = colour; g.beginPath();
      for (let k = 0; k < N; ++k) {
        const x = x0 + pad + (S.t[k] - t0) / Math.max(1e-9, t1 - t0) * (half - pad - 8);
        const y = h - 16 - Math.max(0, Math.min(1, values(k) / scale)) * (h - 30);
        if (k === 0) g.moveTo(x, y); else g.lineTo(x, y);
      }
      g.stroke();
    }
    let emax = 0;
    for (let k = 0; k < N; ++k) emax = Math.max(emax, S.e2p[k]);
    const escale = emax > 0 ? Math.pow(10, Math.ceil(Math.log10(emax * 1000))) / 1000 : 1e-3;
    frameBox(0, "plate 2's position error from its goal", String(Number((escale * 1000).toPrecision(2))), ' mm');
    curve(0, function (k) { return S.e2p[k]; }, escale, '#c0392b');
    frameBox(half, 'stroke use of each leg (0: short end, 1: long end)' +
      (deck ? '' : ', blue ' + data.stages[0].name + ', orange ' + data.stages[1].name), '1', '');
    const colours = ['#4f7db0', '#c08a3e'];
    strokeUse.forEach(function (legs, si) {
      legs.forEach(function (u) { curve(half, function (k) { return u[k]; }, 1, colours[stageList[si] - 1]); });
    });
  }
  function drawCursor() {
    pctx.drawImage(background, 0, 0);
    const w = plot.width, half = w / 2, pad = 34;
    pctx.strokeStyle = '#1c2630';
    [0, half].forEach(function (x0) {
      const x = x0 + pad + (time - t0) / Math.max(1e-9, t1 - t0) * (half - pad - 8);
      pctx.beginPath(); pctx.moveTo(x, 14); pctx.lineTo(x, plot.height - 16); pctx.stroke();
    });
  }
  document.getElementById('legend').innerHTML =
    'legs: <span style="background:#3cb35a"></span>mid-stroke / no force <span style="background:#f2a12e"></span>' +
    'near an end <span style="background:#db1a1a"></span>at the limit the run checked (stroke, or the robot file\'s ' +
    'force limit)    <span style="background:#2a9d8f;opacity:.4"></span>plate 2\'s goal' +
    (deck ? '' : ';  the frame beside the ' + data.stages[0].name + ': the ship\'s motion at full scale');
  for (const el of document.querySelectorAll('#legend span')) el.textContent = '';

  // ---- One frame: the scene, the caption, the cursor and the check.
  let at_ = sampleAt(time);
  function draw() {
    at_ = sampleAt(time);
    const f = frames(at_);
    const J = joints(f);
    if (view) view(f, J, forces(at_));
    caption.textContent = captionText(at_, J);
    slider.value = String(at_.k);
    drawCursor();
    return J;
  }
  function writeCheck(J) {
    document.getElementById('gsp-check').textContent = JSON.stringify({
      requested_t: hash.t === undefined ? null : Number(hash.t), t: time, index: at_.k, sample_t: S.t[at_.k],
      exact: at_.f === 0, webgl: view !== null, stages: J });
  }

  let last = null;
  function tick(now) {
    if (!playing) { last = null; return; }
    if (last !== null) time = Math.min(t1, time + (now - last) / 1000 * Number(speedSelect.value));
    last = now;
    draw();
    frames_++;
    if (time >= t1) { playing = false; playButton.textContent = 'Play'; return; }
    requestAnimationFrame(tick);
  }
  let frames_ = 0;
  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? 'Pause' : 'Play';
    if (on) { if (time >= t1) time = t0; requestAnimationFrame(tick); }
  }
  playButton.addEventListener('click', function () { setPlaying(!playing); });
  document.addEventListener('keydown', function (e) {
    if (e.code === 'Space' && e.target.tagName !== 'SELECT') { e.preventDefault(); setPlaying(!playing); }
  });
  slider.addEventListener('input', function () { time = S.t[Number(slider.value)]; draw(); });
  colourSelect.addEventListener('change', draw);
  window.addEventListener('resize', function () { drawPlots(); drawCursor(); });

  drawPlots();
  writeCheck(draw());
  // A new #t in the URL moves the time there (the page stays loaded).
  window.addEventListener('hashchange', function () {
    hash = readHash();
    writeCheck(draw());
  });
  // #fps: a second after loading (the first frames compile the shaders),
  // plays 3 s and writes the frames drawn per second into #gsp-check's "fps".
  if (hash.fps !== undefined) setTimeout(function () {
    const start = performance.now();
    frames_ = 0;
    setPlaying(true);
    setTimeout(function () {
      const seconds = (performance.now() - start) / 1000;
      const check = JSON.parse(document.getElementById('gsp-check').textContent);
      check.fps = frames_ / seconds;
      document.getElementById('gsp-check').textContent = JSON.stringify(check);
      setPlaying(false);
    }, 3000);
  }, 1000);
})();
