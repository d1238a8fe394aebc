// magloc live view: draws what /ws sends (magloc/view/messages.py: a "layout" message once, then "frame"s).
// Read-only: the page sends nothing to the server. Units as received: mm, µT, degrees, unit axes.
// Tests read the DOM: #pose-<name> data-pose (JSON: seq, t_us, x, y, z), #frames data-count, .sensor data-flags,
// #errplot data-points, body data-state and data-draw (3d or 2d).
// Two ways to draw the scene: three.js WebGL (3d), or flat.js painting the same scene with Canvas 2D (2d) where
// WebGL is missing or runs in software; ?draw=3d or ?draw=2d in the URL picks one.
"use strict";

(() => {
  const { THREE, OrbitControls } = window.THREEBUNDLE;
  const STATUS_COLOURS = { // must match view.css .st-*
    ok: 0x4cc38a, filling: 0x5aa9e6, reset: 0x5aa9e6, stale: 0xe5d25a,
    saturated: 0xf08c2e, chip_error: 0xe5484d, missing: 0x5b6470,
  };
  const ARROW_OK = 0x8fdcff;  // a sensor's measured field; other colours: its worst status bit
  const MAGNET_COLOURS = [0xd84a3a, 0x3a8dd8, 0xd8b43a, 0x9b59d0];
  const TRAIL = 240;          // points in a magnet's fading trail
  const ERR_WINDOW_S = 10;    // error plot span
  // The panel's text is rewritten at most this often: each rewrite makes the browser lay out and compose
  // the page again (several ms of CPU without a GPU), and figures changing faster cannot be read anyway.
  const PANEL_HZ = 10;

  const $ = (id) => document.getElementById(id);
  const fmt = (v, nd = 2) => (v === null || v === undefined || Number.isNaN(v) ? "–" : Number(v).toFixed(nd));
  const worst = (flags) => (flags.length ? flags[0] : "ok");  // messages.py sends the worst bit first

  // -- how to draw ------------------------------------------------------------------------------
  // Software WebGL (SwiftShader, llvmpipe: a machine without a GPU, or a browser that blocks it) spent
  // 40-60 ms a frame on this scene in our measurements, a whole core at 30 Hz; flat.js paints it with about
  // 1 ms of script.
  const SOFTWARE_GL = /swiftshader|llvmpipe|softpipe|software|basic render/i;
  function pickDrawing() {
    const asked = new URLSearchParams(location.search).get("draw");
    let gl = null;
    try { gl = document.createElement("canvas").getContext("webgl2") || document.createElement("canvas").getContext("webgl"); } catch (e) { gl = null; }
    if (!gl) return { mode: "2d", why: "no WebGL in this browser" };
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    const lose = gl.getExtension("WEBGL_lose_context");
    if (lose) lose.loseContext();  // the probe's context: give it back at once
    if (asked === "3d" || asked === "2d") return { mode: asked, why: `asked for (?draw=${asked}; WebGL: ${name})` };
    if (SOFTWARE_GL.test(name)) return { mode: "2d", why: `WebGL runs in software here (${name}); ?draw=3d draws in 3D anyway` };
    return { mode: "3d", why: name };
  }
  const host = $("scene");
  const drawing = pickDrawing();
  let renderer = null, flat = null;
  if (drawing.mode === "3d") {
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (e) {
      drawing.mode = "2d";
      drawing.why = `WebGL failed (${e.message || e})`;
    }
  }
  document.body.dataset.draw = drawing.mode;
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x10141a);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.5, 5000);
  camera.up.set(0, 0, 1);
  let controls = null;
  if (renderer) {
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    host.prepend(renderer.domElement);
    controls = new OrbitControls(camera, renderer.domElement);
  } else {
    flat = window.MAGLOC_FLAT.create(host, camera, THREE, {
      ok: STATUS_COLOURS.ok, arrow: ARROW_OK, background: "#10141a", trail: TRAIL, sigmaScale: () => sigmaScale,
    });
    controls = new OrbitControls(camera, flat.canvas);
  }
  controls.enableDamping = true;
  // A drag or a wheel moves the camera: draw until it settles (damping), then stop.
  controls.addEventListener("change", () => schedule());
  let dragging = false;  // while the user moves the camera the scene follows at the screen's rate
  controls.addEventListener("start", () => { dragging = true; });
  controls.addEventListener("end", () => { dragging = false; });
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(80, -120, 200);
  scene.add(sun);

  const world = { sensors: [], magnets: new Map(), truths: new Map(), extent: 60, centre: new THREE.Vector3() };
  let sigmaScale = Number($("sigma-scale").value);
  let dirty = true;  // the scene changed since it was last rendered
  let scheduled = false, paintedAt = -Infinity;
  // The scene is painted at most PAINT_HZ times a second (?fps=N, 1-60). In 3D that is as often as frames
  // come. Painted flat, on a machine without a GPU, it is 15: each painted frame costs a software browser
  // several ms of CPU on the cores the tracker needs. benchmarks/pipeline.py measured the p99 latency
  // with Chromium showing the page at 1.26-1.60× the no-view figure at 15 Hz, 1.72-1.81× at 30 Hz.
  const PAINT_HZ = Math.min(Math.max(Number(new URLSearchParams(location.search).get("fps")) || (flat ? 15 : 60), 1), 60);
  // Draw on the next animation frame (once, however often asked; at most PAINT_HZ a second unless the
  // camera is being dragged): nothing runs while nothing changes.
  function schedule() {
    if (scheduled) return;
    scheduled = true;
    const wait = dragging ? 0 : paintedAt + 1000 / PAINT_HZ - performance.now();
    if (wait <= 1) requestAnimationFrame(animate);
    else setTimeout(() => requestAnimationFrame(animate), wait);
  }
  function redraw() {
    dirty = true;
    schedule();
  }

  function resize() {
    const w = host.clientWidth, h = host.clientHeight || window.innerHeight;
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(w, h);
    if (flat) flat.setSize(w, h);
    redraw();
  }
  window.addEventListener("resize", resize);

  function setCamera(view) {
    const c = world.centre, d = world.extent * 1.9;
    const dirs = { iso: [0.45, -1.0, 1.0], top: [0, -0.001, 1], side: [0, -1, 0.12] };
    const v = new THREE.Vector3(...dirs[view]).normalize().multiplyScalar(d);
    camera.position.copy(c).add(v);
    controls.target.copy(c);
    controls.update();
    redraw();
  }
  $("cam-iso").onclick = () => setCamera("iso");
  $("cam-top").onclick = () => setCamera("top");
  $("cam-side").onclick = () => setCamera("side");
  $("sigma-scale").onchange = (e) => { sigmaScale = Number(e.target.value); $("key-sigma").textContent = e.target.value; if (lastFrame) { draw(lastFrame); redraw(); } };

  function line(points, colour, opacity = 1) {
    const g = new THREE.BufferGeometry().setFromPoints(points);
    return new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity }));
  }

  function buildArray(layout) {
    const pos = layout.sensors.map((s) => new THREE.Vector3(...s.position_mm));
    const box = new THREE.Box3().setFromPoints(pos);
    box.getCenter(world.centre);
    const size = box.getSize(new THREE.Vector3());
    world.extent = Math.max(size.x, size.y, 40);
    world.centre.z = Math.max(world.centre.z, 0) + 15;
    buildPanelSensors(layout);
    if (flat) { flat.setLayout(layout, box, world.extent); return; }
    // The board: a thin plate under the sensors, with a 10 mm grid.
    const plate = new THREE.Mesh(
      new THREE.BoxGeometry(size.x + 30, size.y + 30, 1.6),
      new THREE.MeshStandardMaterial({ color: 0x1d4d36, roughness: 0.9 }));
    plate.position.set((box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2, box.min.z - 1.6);
    scene.add(plate);
    const grid = new THREE.GridHelper(Math.ceil((world.extent + 60) / 10) * 10, Math.ceil((world.extent + 60) / 10), 0x2f3a46, 0x222a33);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(plate.position.x, plate.position.y, box.min.z - 2.5);
    scene.add(grid);
    scene.add(new THREE.AxesHelper(15));
    for (const s of layout.sensors) {
      const p = new THREE.Vector3(...s.position_mm);
      const chip = new THREE.Mesh(new THREE.BoxGeometry(3, 3, 1), new THREE.MeshStandardMaterial({ color: STATUS_COLOURS.ok }));
      chip.position.copy(p);
      scene.add(chip);
      // The sensor's own axes (rows of axes = its x, y, z in the array frame), 5 mm long.
      const a = s.axes;
      [[a[0], a[1], a[2], 0xe05555], [a[3], a[4], a[5], 0x55c055], [a[6], a[7], a[8], 0x5580e0]].forEach(([x, y, z, c]) => {
        scene.add(line([p, p.clone().add(new THREE.Vector3(x, y, z).multiplyScalar(4))], c, 0.55));
      });
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), p, 1, ARROW_OK, 2.5, 1.6);
      scene.add(arrow);
      world.sensors.push({ id: s.id, chip, arrow });
    }
  }

  function buildPanelSensors(layout) {
    const grid5 = $("sensors");
    grid5.innerHTML = "";
    sensorTiles = [];
    for (const s of layout.sensors) {
      const d = document.createElement("div");
      d.className = "sensor st-ok";
      d.dataset.sensor = s.id;
      d.dataset.flags = "";
      d.innerHTML = `${s.id}<small>–</small>`;
      grid5.appendChild(d);
      sensorTiles.push(d);
    }
  }

  function magnetMesh(colour, size, ghost) {
    const g = new THREE.Group();
    const r = size.diameter / 2, h = size.length / 2;
    const mat = (c) => ghost
      ? new THREE.MeshBasicMaterial({ color: 0xb8c2cc, wireframe: true, transparent: true, opacity: 0.55 })
      : new THREE.MeshStandardMaterial({ color: c, roughness: 0.4, metalness: 0.2 });
    // A cylinder along +Y (three.js' default), north half red-ish, south half grey; turned onto the axis.
    const north = new THREE.Mesh(new THREE.CylinderGeometry(r, r, h, 24), mat(colour));
    north.position.y = h / 2;
    const south = new THREE.Mesh(new THREE.CylinderGeometry(r, r, h, 24), mat(0x9aa4ae));
    south.position.y = -h / 2;
    g.add(north, south);
    const trail = new THREE.Line(
      new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: ghost ? 0.5 : 0.95 }));
    const obj = { group: g, trail, points: [], colour: new THREE.Color(ghost ? 0x9aa4ae : colour) };
    if (!ghost) {
      const ell = new THREE.Mesh(new THREE.SphereGeometry(1, 24, 16),
        new THREE.MeshStandardMaterial({ color: colour, transparent: true, opacity: 0.28, depthWrite: false }));
      obj.ellipsoid = ell;
      scene.add(ell);
    }
    scene.add(g, trail);
    return obj;
  }

  const Y = new THREE.Vector3(0, 1, 0);
  function place(obj, position, axis) {
    const p = new THREE.Vector3(...position);
    obj.group.position.copy(p);
    obj.group.quaternion.setFromUnitVectors(Y, new THREE.Vector3(...axis).normalize());
    obj.group.visible = true;
    obj.points.push(p);
    if (obj.points.length > TRAIL) obj.points.shift();
    const n = obj.points.length, bg = new THREE.Color(0x10141a), col = new Float32Array(n * 3);
    for (let i = 0; i < n; i++) {
      const c = bg.clone().lerp(obj.colour, (i + 1) / n);  // old points fade into the background
      col.set([c.r, c.g, c.b], i * 3);
    }
    obj.trail.geometry.dispose();
    obj.trail.geometry = new THREE.BufferGeometry().setFromPoints(obj.points);
    obj.trail.geometry.setAttribute("color", new THREE.BufferAttribute(col, 3));
  }

  function placeEllipsoid(obj, m) {
    const e = m.ellipsoid, R = e.rotation;  // columns of R: the principal axes; radii along them (mm)
    const c0 = new THREE.Vector3(R[0][0], R[1][0], R[2][0]);
    const c1 = new THREE.Vector3(R[0][1], R[1][1], R[2][1]);
    const c2 = new THREE.Vector3().crossVectors(c0, c1);  // right-handed, whatever eigh's sign
    obj.ellipsoid.quaternion.setFromRotationMatrix(new THREE.Matrix4().makeBasis(c0, c1, c2));
    obj.ellipsoid.scale.set(...e.radii_mm.map((r) => Math.max(r * sigmaScale, 0.05)));
    obj.ellipsoid.position.set(...m.position_mm);
    obj.ellipsoid.visible = true;
  }

  // -- panel ------------------------------------------------------------------------------------
  const errHistory = [];  // [t, error_mm] of the first magnet
  function drawErrPlot() {
    const cv = $("errplot"), g = cv.getContext("2d"), W = cv.width, H = cv.height;
    g.clearRect(0, 0, W, H);
    const pad = { l: 34, r: 6, t: 8, b: 16 };
    if (!errHistory.length) return;
    const tEnd = errHistory[errHistory.length - 1][0], t0 = tEnd - ERR_WINDOW_S;
    while (errHistory.length && errHistory[0][0] < t0) errHistory.shift();
    const ymax = Math.max(0.1, ...errHistory.map((p) => p[1])) * 1.15;
    const x = (t) => pad.l + ((t - t0) / ERR_WINDOW_S) * (W - pad.l - pad.r);
    const y = (v) => H - pad.b - (v / ymax) * (H - pad.t - pad.b);
    g.strokeStyle = "#2a323d"; g.fillStyle = "#8a96a3"; g.font = "10px system-ui"; g.lineWidth = 1;
    for (const f of [0, 0.5, 1]) {
      g.beginPath(); g.moveTo(pad.l, y(ymax * f / 1.15)); g.lineTo(W - pad.r, y(ymax * f / 1.15)); g.stroke();
      g.fillText((ymax * f / 1.15).toFixed(2), 2, y(ymax * f / 1.15) + 3);
    }
    g.fillText(`${ERR_WINDOW_S} s`, W - 26, H - 4);
    g.strokeStyle = "#f08c2e"; g.lineWidth = 1.5; g.beginPath();
    errHistory.forEach(([t, v], i) => (i ? g.lineTo(x(t), y(v)) : g.moveTo(x(t), y(v))));
    g.stroke();
    cv.dataset.points = String(errHistory.length);
  }

  function row(k, v) { return `<tr><td>${k}</td><td>${v}</td></tr>`; }

  function panel(f) {
    const truths = new Map((f.truth || []).map((t) => [t.name, t]));
    $("magnets").innerHTML = f.magnets.map((m) => {
      const t = truths.get(m.name);
      const pos = m.converged
        ? `(${m.position_mm.map((v) => fmt(v)).join(", ")}) ± ${fmt(m.sigma_pos_mm, 3)}`
        : "not converged";
      const ax = m.converged ? `axis (${m.axis.map((v) => fmt(v, 3)).join(", ")}) ± ${fmt(m.sigma_angle_deg, 2)}°` : "";
      const tr = t ? `<div class="truth">truth (${t.position_mm.map((v) => fmt(v)).join(", ")}) · error ${fmt(m.error_mm, 3)} mm, ${fmt(m.error_deg, 2)}°</div>` : "";
      const p = m.position_mm || [null, null, null];
      // data-pose: seq and position in one attribute, so that a reader gets one frame's values.
      const dp = JSON.stringify({ seq: f.seq, t_us: f.t_us, x: p[0], y: p[1], z: p[2], converged: m.converged });
      return `<div class="magnet${m.converged ? "" : " lost"}" id="pose-${m.name}" data-pose='${dp}'>`
        + `<span class="name">${m.name}</span> ${pos}<div>${ax}</div>${tr}</div>`;
    }).join("");
    const s = f.status || {}, lost = s.lost || {}, lat = s.latency_ms;
    const chi = f.magnets.map((m) => fmt(m.chi2_dof, 2)).join(", ");
    $("status").innerHTML = [
      row("cycle rate", `${fmt(s.rate_hz, 1)} Hz`),
      row("cycles", `${s.cycles ?? "–"} (seq ${f.seq}, t ${fmt(f.t, 2)} s)`),
      row("lost", `${lost.gap_cycles ?? 0} gap · ${lost.device_drops ?? 0} device · ${lost.bad_frames ?? 0} bad frames · ${lost.skipped ?? 0} skipped`),
      row("latency", lat ? `${fmt(lat.last, 2)} ms (p50 ${fmt(lat.p50, 2)}, p99 ${fmt(lat.p99, 2)})` : "–"),
      row("χ²/dof", chi || "–"),
      row("valid sensors", `${f.n_valid} / ${f.sensors.status.length}`),
      row("frames shown", `<span id="frames" data-count="${framesShown}">${framesShown}</span>`),
    ].join("");
    const bad = {};
    sensorTiles.forEach((el, k) => {
      const flags = f.sensors.flags[k], b = f.sensors.field_ut[k];
      const st = worst(flags), joined = flags.join(" ");
      if (el.dataset.flags !== joined || el.dataset.status !== String(f.sensors.status[k])) {  // status rarely changes
        el.className = `sensor st-${st}`;
        el.dataset.flags = joined;
        el.dataset.status = String(f.sensors.status[k]);
        el.title = `sensor ${el.dataset.sensor}: status 0x${f.sensors.status[k].toString(16).padStart(2, "0")} ${flags.join(", ") || "ok"}`;
      }
      const text = st === "missing" ? "missing" : `${fmt(Math.hypot(...b), 0)} µT`;
      if (el.lastChild.textContent !== text) el.lastChild.textContent = text;
      if (st !== "ok" && st !== "filling" && st !== "reset") bad[st] = (bad[st] || 0) + 1;
    });
    $("sensor-summary").textContent = Object.keys(bad).length
      ? "(" + Object.entries(bad).map(([k, n]) => `${n} ${k}`).join(", ") + ")" : "(all ok)";
    if (errHistory.length) {
      $("err-section").hidden = false;
      drawErrPlot();
    }
  }

  // The first magnet's error against the truth, every frame (the plot is drawn with the panel).
  function recordError(f) {
    const m0 = f.magnets[0];
    if (f.truth && m0 && m0.error_mm !== undefined && m0.error_mm !== null) errHistory.push([f.t, m0.error_mm]);
  }

  // The panel shows the newest frame at most PANEL_HZ times a second, in the same animation frame as a
  // paint of the scene: a browser without a GPU pays several ms for every frame it composes, so the two
  // share one. A frame that came sooner is shown when the interval is up: the last frame of a stream is
  // always the one on the panel.
  let panelAt = -Infinity, panelStale = false, panelTimer = null;
  function showPanel(now) {
    panelAt = now;
    panelStale = false;
    if (lastFrame) panel(lastFrame);
  }

  // -- frames -------------------------------------------------------------------------------------
  let layout = null, lastFrame = null, framesShown = 0, paused = false, heldBack = 0, latestWhilePaused = null;
  let sensorTiles = [];

  function draw(f) {
    const size = layout.magnet_size_mm;
    f.sensors.field_ut.forEach((b, k) => {
      const st = worst(f.sensors.flags[k]);
      const colour = STATUS_COLOURS[st] ?? STATUS_COLOURS.ok;
      const v = new THREE.Vector3(...b), mag = v.length();
      // Arrow length grows with log |B| so that 1 µT and 5 mT both read; no arrow for a missing sensor.
      const shown = st !== "missing" && mag > 0;
      const length = 4 + 6 * Math.log10(1 + mag);
      const arrowColour = st === "ok" || st === "filling" || st === "reset" ? ARROW_OK : colour;
      if (flat) { flat.setSensor(k, colour, shown ? v.normalize() : null, length, arrowColour); return; }
      const s = world.sensors[k];
      s.chip.material.color.setHex(colour);
      s.arrow.visible = shown;
      if (shown) {
        s.arrow.setDirection(v.normalize());
        s.arrow.setLength(length, 2.4, 1.5);
        s.arrow.setColor(arrowColour);
      }
    });
    if (flat) {
      f.magnets.forEach((m, k) => flat.place(m.name, MAGNET_COLOURS[k % MAGNET_COLOURS.length], false,
        m.converged ? m.position_mm : null, m.axis, m.ellipsoid));
      for (const t of f.truth || []) flat.place(`truth ${t.name}`, 0x9aa4ae, true, t.position_mm, t.axis, null);
      return;
    }
    f.magnets.forEach((m, k) => {
      if (!world.magnets.has(m.name)) world.magnets.set(m.name, magnetMesh(MAGNET_COLOURS[k % MAGNET_COLOURS.length], size, false));
      const obj = world.magnets.get(m.name);
      if (m.converged) { place(obj, m.position_mm, m.axis); placeEllipsoid(obj, m); }
      else { obj.group.visible = false; obj.ellipsoid.visible = false; }
    });
    for (const t of f.truth || []) {
      if (!world.truths.has(t.name)) world.truths.set(t.name, magnetMesh(0, size, true));
      place(world.truths.get(t.name), t.position_mm, t.axis);
    }
  }

  function onFrame(f) {
    if (paused) {
      heldBack++;
      latestWhilePaused = f;
      $("pause").dataset.held = String(heldBack);
      $("pause").textContent = `Resume (${heldBack} new)`;
      return;
    }
    framesShown++;
    lastFrame = f;
    draw(f);
    redraw();
    recordError(f);
    panelStale = true;
  }

  $("pause").onclick = () => {
    paused = !paused;
    if (paused) showPanel(performance.now());  // the panel shows the frame the view stops at
    $("pause").textContent = paused ? "Resume" : "Pause";
    document.body.dataset.state = paused ? "paused" : "live";
    $("conn").textContent = paused ? "paused" : "live";
    $("pause").dataset.held = "0";
    if (!paused && latestWhilePaused) { const f = latestWhilePaused; latestWhilePaused = null; heldBack = 0; onFrame(f); }
  };

  function connect() {
    const ws = new WebSocket(`ws://${location.host}/ws`);
    ws.onmessage = (ev) => {
      const msg = JSON.parse(ev.data);
      if (msg.type === "layout") {
        if (!layout) {
          layout = msg;
          $("title").textContent = msg.title;
          document.title = msg.title;
          buildArray(msg);
          resize();
          setCamera("iso");
        }
        document.body.dataset.state = paused ? "paused" : "live";
        $("conn").textContent = paused ? "paused" : "live";
      } else if (msg.type === "frame" && layout) {
        onFrame(msg);
      } else if (msg.type === "error") {
        $("conn").textContent = "frame error";
        $("conn").title = msg.text;
      }
    };
    ws.onclose = () => {
      document.body.dataset.state = "closed";
      $("conn").textContent = "disconnected";
      setTimeout(connect, 2000);  // the run may come back (or this was a hiccup)
    };
  }

  // Render only when something changed (a frame, the camera): a browser on the tracker's machine then
  // uses as little CPU as it can (WebGL may be rendered in software there).
  function animate() {
    scheduled = false;
    const now = performance.now();
    const moved = controls.update();  // true while the camera still glides after a drag
    if (dirty || moved) {
      paintedAt = now;
      if (renderer) renderer.render(scene, camera); else flat.render();
      dirty = false;
    }
    if (panelStale && !paused) {
      if (now - panelAt >= 1000 / PANEL_HZ - 2) showPanel(now);  // 2 ms: the animation frames' jitter
      else if (panelTimer === null) panelTimer = setTimeout(() => { panelTimer = null; schedule(); }, panelAt + 1000 / PANEL_HZ - now);
    }
    if (moved) schedule();
  }
  $("help").dataset.three = THREE.REVISION;
  $("help").textContent += ` · three.js r${THREE.REVISION} · drawn in ${drawing.mode.toUpperCase()}`;
  $("help").title = `drawn in ${drawing.mode.toUpperCase()}: ${drawing.why}; painted at most ${PAINT_HZ} times a second (?fps=N)`;
  $("scene").dataset.paintHz = String(PAINT_HZ);
  resize();
  connect();
})();
