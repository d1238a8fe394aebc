// magloc live view, drawn flat: the scene of view.js projected with its own camera and painted with Canvas 2D.
// view.js uses it where WebGL is missing or rendered in software (no GPU). On our 2-core test machine,
// headless Chromium's software WebGL (SwiftShader) took 40-60 ms to render one frame of the 3D scene at 940×720.
// At 30 Hz that kept a whole core busy beside the tracker. This painter takes about 1 ms of script a frame.
// It gets the same data as the 3D scene (must match view.js: sensors, magnets, truths, sigma scale). It
// draws in painter's order: board, sensors, trails, truths, ellipsoids, magnets. The magnets sit above the board.
"use strict";

window.MAGLOC_FLAT = (() => {
  const css = (hex) => "#" + hex.toString(16).padStart(6, "0");
  const TRAIL_BANDS = 8;  // a trail fades in this many steps (one path each)

  function create(host, camera, THREE, opts) {
    const canvas = document.createElement("canvas");
    canvas.dataset.renders = "0";
    const g = canvas.getContext("2d");
    const tmp = new THREE.Vector3(), right = new THREE.Vector3();
    let W = 1, H = 1, dpr = 1;
    const board = { plate: [], grid: [], axes: [] };
    let sensors = [];                   // {p, axes: [Vector3 ×3], dir: Vector3 | null, length, colour, arrow}
    const magnets = new Map();          // name -> {colour, ghost, points, position, axis, ellipsoid, visible}
    let size = { diameter: 5, length: 5 };

    // Pixel coordinates of a point in the array frame (mm), or null behind the camera.
    function px(v) {
      tmp.copy(v).project(camera);
      if (!(tmp.z > -1 && tmp.z < 1)) return null;
      return [(tmp.x + 1) * 0.5 * W, (1 - tmp.y) * 0.5 * H];
    }
    // Pixels per mm at a point, across the line of sight.
    function scaleAt(v) {
      const a = px(v);
      right.setFromMatrixColumn(camera.matrixWorld, 0);
      const b = px(tmp.copy(v).add(right));
      return a && b ? Math.hypot(b[0] - a[0], b[1] - a[1]) : 0;
    }
    function polyline(points) {
      let open = false;
      for (const v of points) {
        const q = px(v);
        if (!q) { open = false; continue; }
        if (open) g.lineTo(q[0], q[1]); else { g.moveTo(q[0], q[1]); open = true; }
      }
    }
    function segment(a, b) {
      const p = px(a), q = px(b);
      if (p && q) { g.moveTo(p[0], p[1]); g.lineTo(q[0], q[1]); }
    }

    function setSize(w, h) {
      dpr = Math.min(window.devicePixelRatio || 1, 2);
      W = w; H = h;
      canvas.width = Math.max(1, Math.round(w * dpr));
      canvas.height = Math.max(1, Math.round(h * dpr));
      canvas.style.width = `${w}px`;
      canvas.style.height = `${h}px`;
    }

    // The board (a plate under the sensors with a 10 mm grid), the array's axes and each sensor's own axes.
    function setLayout(layout, box, extent) {
      const z = box.min.z - 0.8, m = 15;
      const [x0, x1, y0, y1] = [box.min.x - m, box.max.x + m, box.min.y - m, box.max.y + m];
      board.plate = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map(([x, y]) => new THREE.Vector3(x, y, z));
      const half = Math.ceil((extent + 60) / 20) * 10, cx = (x0 + x1) / 2, cy = (y0 + y1) / 2, zg = box.min.z - 2.5;
      board.grid = [];
      for (let d = -half; d <= half + 1e-9; d += 10) {
        board.grid.push([new THREE.Vector3(cx + d, cy - half, zg), new THREE.Vector3(cx + d, cy + half, zg)]);
        board.grid.push([new THREE.Vector3(cx - half, cy + d, zg), new THREE.Vector3(cx + half, cy + d, zg)]);
      }
      const o = new THREE.Vector3();
      board.axes = [[1, 0, 0, 0xe05555], [0, 1, 0, 0x55c055], [0, 0, 1, 0x5580e0]]
        .map(([x, y, zz, c]) => [o, new THREE.Vector3(x, y, zz).multiplyScalar(15), css(c)]);
      sensors = layout.sensors.map((s) => {
        const a = s.axes, p = new THREE.Vector3(...s.position_mm);
        const axes = [[a[0], a[1], a[2]], [a[3], a[4], a[5]], [a[6], a[7], a[8]]]
          .map((r) => p.clone().add(new THREE.Vector3(...r).multiplyScalar(4)));
        return { p, axes, dir: null, length: 0, colour: css(opts.ok), arrow: css(opts.arrow) };
      });
      size = layout.magnet_size_mm;
    }

    // One display frame: view.js has already worked out each sensor's colours and arrow (dir null: none).
    function setSensor(k, colour, dir, length, arrowColour) {
      const s = sensors[k];
      s.colour = css(colour);
      s.dir = dir ? dir.clone() : null;
      s.length = length;
      s.arrow = css(arrowColour);
    }
    function place(name, colour, ghost, position, axis, ellipsoid) {
      let m = magnets.get(name);
      if (!m) { m = { colour: css(colour), ghost, points: [] }; magnets.set(name, m); }
      m.visible = position !== null;
      if (!m.visible) return;
      m.position = new THREE.Vector3(...position);
      m.axis = new THREE.Vector3(...axis).normalize();
      m.ellipsoid = ellipsoid;
      m.points.push(m.position);
      if (m.points.length > opts.trail) m.points.shift();
    }

    function drawArrow(s) {
      const tip = s.p.clone().addScaledVector(s.dir, s.length);
      const base = s.p.clone().addScaledVector(s.dir, Math.max(s.length - 2.4, 0));
      const a = px(s.p), b = px(base), t = px(tip);
      if (!a || !b || !t) return;
      g.moveTo(a[0], a[1]); g.lineTo(t[0], t[1]);
      const dx = t[0] - b[0], dy = t[1] - b[1], w = 0.45;  // head half-width per head length
      g.moveTo(t[0], t[1]); g.lineTo(b[0] - dy * w, b[1] + dx * w); g.lineTo(b[0] + dy * w, b[1] - dx * w); g.lineTo(t[0], t[1]);
    }

    // The 1σ ellipsoid's outline: the image of its principal axes under the camera, near its centre
    // (affine there): the shape matrix Σ d dᵀ over the projected semi-axes d, drawn as its ellipse.
    function drawEllipsoid(m, sigmaScale) {
      const e = m.ellipsoid, R = e.rotation, c = px(m.position);
      if (!c) return;
      let sxx = 0, sxy = 0, syy = 0;
      for (let i = 0; i < 3; i++) {
        const r = Math.max(e.radii_mm[i] * sigmaScale, 0.05);
        const q = px(tmp.set(R[0][i], R[1][i], R[2][i]).multiplyScalar(r).add(m.position));
        if (!q) return;
        const dx = q[0] - c[0], dy = q[1] - c[1];
        sxx += dx * dx; sxy += dx * dy; syy += dy * dy;
      }
      const tr = (sxx + syy) / 2, det = Math.sqrt(Math.max(((sxx - syy) / 2) ** 2 + sxy * sxy, 0));
      const a = Math.sqrt(tr + det), b = Math.sqrt(Math.max(tr - det, 0)), angle = 0.5 * Math.atan2(2 * sxy, sxx - syy);
      g.globalAlpha = 0.28; g.fillStyle = m.colour;
      g.beginPath(); g.ellipse(c[0], c[1], Math.max(a, 0.5), Math.max(b, 0.5), angle, 0, 2 * Math.PI); g.fill();
      g.globalAlpha = 1;
    }

    // A magnet: a bar as wide as its diameter from its south to its north end (north half coloured);
    // the truth's ghost: its outline only, dashed.
    function drawMagnet(m) {
      const h = size.length / 2;
      const n = px(m.position.clone().addScaledVector(m.axis, h));
      const s = px(m.position.clone().addScaledVector(m.axis, -h));
      const c = px(m.position);
      if (!n || !s || !c) return;
      const width = Math.max(size.diameter * scaleAt(m.position), 2);
      if (m.ghost) {
        let dx = n[0] - s[0], dy = n[1] - s[1];
        const len = Math.hypot(dx, dy) || 1;
        dx = (-dy / len) * width / 2; dy = ((n[0] - s[0]) / len) * width / 2;
        g.setLineDash([3, 3]); g.lineWidth = 1.2; g.strokeStyle = "rgba(184,194,204,0.8)";
        g.beginPath();
        g.moveTo(s[0] + dx, s[1] + dy); g.lineTo(n[0] + dx, n[1] + dy); g.lineTo(n[0] - dx, n[1] - dy);
        g.lineTo(s[0] - dx, s[1] - dy); g.closePath(); g.moveTo(c[0] + dx, c[1] + dy); g.lineTo(c[0] - dx, c[1] - dy);
        g.stroke(); g.setLineDash([]);
        return;
      }
      g.lineCap = "round"; g.lineWidth = width;
      g.strokeStyle = "#9aa4ae"; g.beginPath(); g.moveTo(s[0], s[1]); g.lineTo(c[0], c[1]); g.stroke();
      g.strokeStyle = m.colour; g.beginPath(); g.moveTo(c[0], c[1]); g.lineTo(n[0], n[1]); g.stroke();
      g.lineCap = "butt";
    }

    function drawTrail(m) {
      const pts = m.points, n = pts.length;
      if (n < 2) return;
      g.strokeStyle = m.ghost ? "#9aa4ae" : m.colour; g.lineWidth = 1.5;
      for (let band = 0; band < TRAIL_BANDS; band++) {
        const i0 = Math.floor((band * (n - 1)) / TRAIL_BANDS), i1 = Math.floor(((band + 1) * (n - 1)) / TRAIL_BANDS);
        if (i1 <= i0) continue;
        g.globalAlpha = ((band + 1) / TRAIL_BANDS) * (m.ghost ? 0.5 : 0.95);  // old points fade out
        g.beginPath(); polyline(pts.slice(i0, i1 + 1)); g.stroke();
      }
      g.globalAlpha = 1;
    }

    function render() {
      camera.updateMatrixWorld();
      g.setTransform(dpr, 0, 0, dpr, 0, 0);
      g.fillStyle = opts.background; g.fillRect(0, 0, W, H);
      if (board.plate.length) {
        g.fillStyle = "#1d4d36"; g.beginPath(); polyline(board.plate); g.closePath(); g.fill();
      }
      g.strokeStyle = "#2f3a46"; g.lineWidth = 1; g.beginPath();
      for (const [a, b] of board.grid) segment(a, b);
      g.stroke();
      for (const [a, b, c] of board.axes) { g.strokeStyle = c; g.lineWidth = 1.5; g.beginPath(); segment(a, b); g.stroke(); }
      g.globalAlpha = 0.55; g.lineWidth = 1;
      for (const s of sensors) {
        s.axes.forEach((end, i) => {
          g.strokeStyle = ["#e05555", "#55c055", "#5580e0"][i]; g.beginPath(); segment(s.p, end); g.stroke();
        });
      }
      g.globalAlpha = 1;
      for (const s of sensors) {
        const q = px(s.p), chip = Math.max(3 * scaleAt(s.p), 3);  // a 3 mm chip, at least 3 px
        if (q) { g.fillStyle = s.colour; g.fillRect(q[0] - chip / 2, q[1] - chip / 2, chip, chip); }
      }
      g.lineWidth = 1.5;
      for (const colour of new Set(sensors.map((s) => s.arrow))) {  // one path per arrow colour (mostly one)
        g.strokeStyle = colour; g.fillStyle = colour; g.beginPath();
        for (const s of sensors) if (s.dir && s.arrow === colour) drawArrow(s);
        g.stroke(); g.fill();
      }
      const shown = [...magnets.values()].filter((m) => m.visible);
      for (const m of shown) drawTrail(m);
      for (const m of shown) if (m.ghost) drawMagnet(m);
      for (const m of shown) if (!m.ghost && m.ellipsoid) drawEllipsoid(m, opts.sigmaScale());
      for (const m of shown) if (!m.ghost) drawMagnet(m);
      canvas.dataset.renders = String(Number(canvas.dataset.renders) + 1);
    }

    host.prepend(canvas);
    return { canvas, setSize, setLayout, setSensor, place, render };
  }

  return { create };
})();
