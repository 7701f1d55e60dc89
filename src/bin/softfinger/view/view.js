// The viewer of `softfinger view`: draws the scene data of this page (scene.rs) with a small
// canvas renderer (flat-shaded triangles sorted back to front, perspective orbit camera), one
// view per run on a shared clock, and a live plot of the tracking error under each.
"use strict";
(function () {
  const scene = JSON.parse(document.getElementById("scene-data").textContent);
  const BACKGROUND = [244, 246, 248];
  const FIELD_OF_VIEW = (35 * Math.PI) / 180;
  const COLORS = {
    link: [112, 128, 150],
    joint: [52, 63, 78],
    rail: "rgba(60,70,85,0.55)",
    tipClosed: [70, 170, 95],
    tipOpen: [165, 170, 176],
    objectLight: [240, 205, 140],
    objectDark: [206, 150, 62],
    ghost: "rgba(40,90,200,0.85)",
    force: "rgb(215,40,40)",
    grid: "rgba(120,130,140,0.25)",
    translation: "rgb(30,90,200)",
    rotation: "rgb(200,100,20)",
  };

  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => Math.sqrt(dot(a, a));
  const normalize = (a) => scale(a, 1 / (norm(a) || 1));
  const rotate = (m, v) => [
    m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
    m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
    m[6] * v[0] + m[7] * v[1] + m[8] * v[2],
  ];
  const rgb = (c) => `rgb(${c[0] | 0},${c[1] | 0},${c[2] | 0})`;

  // A fingertip as drawn with exaggeration `factor`: the rule of DrawnTip in scene.rs.
  function drawnTip(tip, radius, factor) {
    const base = add(tip.undeformed, scale(tip.deformation, factor));
    const pole = tip.contact ? sub(add(tip.undeformed, scale(tip.normal, radius)), base) : scale(tip.normal, radius);
    return {
      base,
      pole,
      radius1: scale(tip.tangent, radius),
      radius2: scale(tip.binormal, radius),
      flattening: tip.contact ? factor * tip.normal_deformation : 0,
    };
  }

  // Index of the sample shown at time t: the last at or before it (frame_at in scene.rs).
  function frameIndex(times, t) {
    let low = 0;
    let high = times.length;
    while (low < high) {
      const middle = (low + high) >> 1;
      if (times[middle] <= t) low = middle + 1;
      else high = middle;
    }
    return Math.max(low - 1, 0);
  }

  const camera = Object.assign({}, scene.camera);

  function view(width, height) {
    const c = Math.cos(camera.elevation);
    const eye = add(camera.target, scale([c * Math.cos(camera.azimuth), c * Math.sin(camera.azimuth), Math.sin(camera.elevation)], camera.distance));
    const forward = normalize(sub(camera.target, eye));
    const right = normalize(cross(forward, [0, 0, 1]));
    const up = cross(right, forward);
    const focal = height / (2 * Math.tan(FIELD_OF_VIEW / 2));
    const light = normalize(add(add(scale(forward, -1), scale(up, 0.7)), scale(right, -0.4)));
    return {
      forward,
      light,
      project(p) {
        const r = sub(p, eye);
        const depth = Math.max(dot(r, forward), 1e-6);
        return [width / 2 + (focal * dot(r, right)) / depth, height / 2 - (focal * dot(r, up)) / depth, depth];
      },
    };
  }

  // Collects triangles and lines, then paints them back to front.
  class Painter {
    constructor(camera) {
      this.camera = camera;
      this.items = [];
      this.overlay = [];
    }
    triangle(a, b, c, color) {
      const perpendicular = cross(sub(b, a), sub(c, a));
      // The poles' fans have triangles of no area; their outline would draw a dark line.
      if (norm(perpendicular) < 1e-14) return;
      const n = normalize(perpendicular);
      const shade = 0.35 + 0.65 * Math.abs(dot(n, this.camera.light));
      const points = [a, b, c].map((p) => this.camera.project(p));
      const depth = (points[0][2] + points[1][2] + points[2][2]) / 3;
      this.items.push({ points, depth, fill: rgb(scale(color, shade)) });
    }
    quad(a, b, c, d, color) {
      this.triangle(a, b, c, color);
      this.triangle(a, c, d, color);
    }
    line(a, b, stroke, width, dash) {
      const points = [a, b].map((p) => this.camera.project(p));
      this.items.push({ points, depth: (points[0][2] + points[1][2]) / 2 - 1e-9, stroke, width, dash });
    }
    arrow(from, to, stroke) {
      this.overlay.push({ from: this.camera.project(from), to: this.camera.project(to), stroke });
    }
    paint(context) {
      this.items.sort((p, q) => q.depth - p.depth);
      for (const item of this.items) {
        context.beginPath();
        context.moveTo(item.points[0][0], item.points[0][1]);
        for (const p of item.points.slice(1)) context.lineTo(p[0], p[1]);
        if (item.fill) {
          context.closePath();
          context.fillStyle = item.fill;
          context.strokeStyle = item.fill;
          context.lineWidth = 0.6;
          context.fill();
          context.stroke();
        } else {
          context.strokeStyle = item.stroke;
          context.lineWidth = item.width;
          context.setLineDash(item.dash || []);
          context.stroke();
          context.setLineDash([]);
        }
      }
      for (const arrow of this.overlay) {
        const [x0, y0] = arrow.from;
        const [x1, y1] = arrow.to;
        const length = Math.hypot(x1 - x0, y1 - y0);
        if (length < 1) continue;
        const [ux, uy] = [(x1 - x0) / length, (y1 - y0) / length];
        const head = Math.min(10, 0.4 * length);
        context.strokeStyle = arrow.stroke;
        context.fillStyle = arrow.stroke;
        context.lineWidth = 2.5;
        context.beginPath();
        context.moveTo(x0, y0);
        context.lineTo(x1 - ux * head, y1 - uy * head);
        context.stroke();
        context.beginPath();
        context.moveTo(x1, y1);
        context.lineTo(x1 - ux * head - uy * head * 0.5, y1 - uy * head + ux * head * 0.5);
        context.lineTo(x1 - ux * head + uy * head * 0.5, y1 - uy * head - ux * head * 0.5);
        context.closePath();
        context.fill();
      }
    }
  }

  // Two unit vectors perpendicular to `axis` and to each other.
  function perpendiculars(axis) {
    const u = normalize(axis);
    const helper = Math.abs(u[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const e1 = normalize(cross(u, helper));
    return [e1, cross(u, e1)];
  }

  function cylinder(painter, from, to, radius, sides, color) {
    const [e1, e2] = perpendiculars(sub(to, from));
    const ring = (center) =>
      Array.from({ length: sides }, (_, k) => {
        const angle = (2 * Math.PI * (k + 0.5)) / sides;
        return add(center, add(scale(e1, radius * Math.cos(angle)), scale(e2, radius * Math.sin(angle))));
      });
    const [a, b] = [ring(from), ring(to)];
    for (let k = 0; k < sides; k++) {
      const next = (k + 1) % sides;
      painter.quad(a[k], a[next], b[next], b[k], color);
      painter.triangle(from, a[next], a[k], color);
      painter.triangle(to, b[k], b[next], color);
    }
  }

  function sphere(painter, pose, radius, colorOf) {
    const [stacks, slices] = [12, 18];
    const at = (i, j) => {
      const theta = (Math.PI * i) / stacks;
      const phi = (2 * Math.PI * j) / slices;
      const local = [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
      return add(pose.position, scale(rotate(pose.rotation, local), radius));
    };
    for (let i = 0; i < stacks; i++) {
      for (let j = 0; j < slices; j++) {
        const theta = (Math.PI * (i + 0.5)) / stacks;
        const phi = (2 * Math.PI * (j + 0.5)) / slices;
        const color = colorOf([Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)]);
        painter.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), color);
      }
    }
  }

  function hemisphere(painter, drawn, color) {
    const [stacks, slices] = [6, 16];
    const at = (i, j) => {
      const theta = ((Math.PI / 2) * i) / stacks;
      const phi = (2 * Math.PI * j) / slices;
      return add(
        drawn.base,
        add(scale(drawn.pole, Math.cos(theta)), add(scale(drawn.radius1, Math.sin(theta) * Math.cos(phi)), scale(drawn.radius2, Math.sin(theta) * Math.sin(phi)))),
      );
    };
    for (let j = 0; j < slices; j++) {
      for (let i = 0; i < stacks; i++) painter.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), color);
      painter.triangle(drawn.base, at(stacks, j), at(stacks, j + 1), color);
    }
  }

  function circle(painter, pose, radius, axes, stroke) {
    const segments = 32;
    for (let k = 0; k < segments; k++) {
      const point = (s) => {
        const angle = (2 * Math.PI * s) / segments;
        const local = add(scale(axes[0], Math.cos(angle) * radius), scale(axes[1], Math.sin(angle) * radius));
        return add(pose.position, rotate(pose.rotation, local));
      };
      painter.line(point(k), point(k + 1), stroke, 1.5, [5, 4]);
    }
  }

  function grid(painter, run) {
    const z = camera.target[2] - 1.3 * run.object_radius;
    const extent = scene.camera.distance * 0.3;
    const step = Math.pow(10, Math.floor(Math.log10(extent / 4)));
    const count = Math.floor(extent / step);
    const [cx, cy] = [Math.round(camera.target[0] / step) * step, Math.round(camera.target[1] / step) * step];
    for (let k = -count; k <= count; k++) {
      painter.line([cx + k * step, cy - count * step, z], [cx + k * step, cy + count * step, z], COLORS.grid, 1);
      painter.line([cx - count * step, cy + k * step, z], [cx + count * step, cy + k * step, z], COLORS.grid, 1);
    }
  }

  function drawScene(canvas, run, frame, factor) {
    const context = canvas.getContext("2d");
    const [width, height] = [canvas.width, canvas.height];
    context.fillStyle = rgb(BACKGROUND);
    context.fillRect(0, 0, width, height);
    const painter = new Painter(view(width, height));
    grid(painter, run);
    const radius = run.object_radius;
    sphere(painter, frame.object, radius, (local) => (local[0] * local[1] * local[2] >= 0 ? COLORS.objectLight : COLORS.objectDark));
    if (frame.ghost) {
      for (const axes of [[[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [0, 0, 1]], [[0, 0, 1], [1, 0, 0]]]) {
        circle(painter, frame.ghost, radius * 1.02, axes, COLORS.ghost);
      }
      painter.line(frame.ghost.position, add(frame.ghost.position, scale(rotate(frame.ghost.rotation, [1, 0, 0]), 1.4 * radius)), COLORS.ghost, 2, [5, 4]);
    }
    frame.fingers.forEach((finger, index) => {
      const shape = run.fingers[index];
      for (const [a, b] of finger.links) cylinder(painter, a, b, shape.link_radius, 8, COLORS.link);
      for (const [a, b] of finger.rails) painter.line(a, b, COLORS.rail, 2, [3, 3]);
      for (const joint of finger.joints) {
        const half = scale(joint.axis, joint.kind === "revolute" ? 1.3 * shape.link_radius : 1.6 * shape.link_radius);
        const sides = joint.kind === "revolute" ? 12 : 4;
        cylinder(painter, sub(joint.position, half), add(joint.position, half), 1.5 * shape.link_radius, sides, COLORS.joint);
      }
      const drawn = drawnTip(finger.tip, shape.tip_radius, factor);
      if (norm(sub(drawn.base, finger.tip_center)) > 1e-6) cylinder(painter, finger.tip_center, drawn.base, shape.link_radius, 8, COLORS.link);
      hemisphere(painter, drawn, finger.tip.contact ? COLORS.tipClosed : COLORS.tipOpen);
      const contactPoint = add(finger.tip.undeformed, scale(finger.tip.normal, shape.tip_radius));
      painter.arrow(contactPoint, add(contactPoint, scale(finger.force, scene.force_scale)), COLORS.force);
    });
    painter.paint(context);
  }

  function drawPlot(canvas, run, index) {
    const context = canvas.getContext("2d");
    const [width, height] = [canvas.width, canvas.height];
    context.fillStyle = rgb(BACKGROUND);
    context.fillRect(0, 0, width, height);
    const duration = scene.duration;
    const x = (t) => 50 + ((width - 60) * t) / duration;
    context.font = "11px sans-serif";
    const series = [
      ["translation_error", "|e| translation", "m", COLORS.translation],
      ["rotation_error", "|e| rotation", "rad", COLORS.rotation],
    ].filter(([key]) => run.frames[0][key] !== null && run.frames[0][key] !== undefined);
    if (series.length === 0) {
      context.fillStyle = "#4a5764";
      context.fillText("no desired motion recorded: no tracking error", 50, height / 2);
      return;
    }
    series.forEach(([key, name, unit, color], k) => {
      const largest = run.frames.reduce((m, f) => Math.max(m, f[key]), 0) || 1;
      const y = (value) => height - 14 - ((height - 30) * value) / largest;
      context.strokeStyle = color;
      context.lineWidth = 1.5;
      context.beginPath();
      for (let i = 0; i <= index; i++) {
        const method = i === 0 ? "moveTo" : "lineTo";
        context[method](x(run.time[i]), y(run.frames[i][key]));
      }
      context.stroke();
      context.fillStyle = color;
      context.fillText(`${name} (max ${largest.toExponential(2)} ${unit}): ${run.frames[index][key].toExponential(3)} ${unit}`, 52 + k * 280, 11);
    });
    context.strokeStyle = "#8895a2";
    context.lineWidth = 1;
    context.beginPath();
    context.moveTo(50, height - 14);
    context.lineTo(width - 10, height - 14);
    context.moveTo(x(run.time[index]), 14);
    context.lineTo(x(run.time[index]), height - 14);
    context.stroke();
    context.fillStyle = "#4a5764";
    context.fillText("0 s", 40, height - 2);
    context.fillText(`${duration.toFixed(2)} s`, width - 50, height - 2);
  }

  function stateText(run, index) {
    const frame = run.frames[index];
    const lines = [`t = ${run.time[index].toFixed(4)} s (sample ${index + 1} of ${run.time.length})`];
    frame.fingers.forEach((finger, i) => {
      const state = finger.tip.contact ? "contact" : "OPEN   ";
      lines.push(`tip ${i + 1}: ${state}  d_n = ${finger.tip.normal_deformation.toExponential(3)} m  |f| = ${norm(finger.force).toFixed(3)} N`);
    });
    return lines.join("\n");
  }

  // Page state and controls.
  scene.duration = scene.runs.reduce((m, run) => Math.max(m, run.time[run.time.length - 1]), 0);
  const views = [];
  const container = document.getElementById("runs");
  for (const run of scene.runs) {
    const element = document.createElement("div");
    element.className = "run";
    element.innerHTML = '<h2></h2><canvas class="scene"></canvas><div class="state"></div><canvas class="plot"></canvas>';
    element.querySelector("h2").textContent = run.label;
    container.appendChild(element);
    views.push({ run, element, canvas: element.querySelector("canvas.scene"), plot: element.querySelector("canvas.plot"), text: element.querySelector(".state") });
  }
  const controls = {
    play: document.getElementById("play"),
    time: document.getElementById("time"),
    timeText: document.getElementById("time-text"),
    speed: document.getElementById("speed"),
    exaggeration: document.getElementById("exaggeration"),
    exaggerationText: document.getElementById("exaggeration-text"),
  };
  const period = scene.runs[0].time.length > 1 ? scene.runs[0].time[1] - scene.runs[0].time[0] : 0.001;
  controls.time.max = String(scene.duration);
  controls.time.step = String(period);
  controls.exaggeration.max = String(scene.max_exaggeration);
  document.getElementById("force-text").textContent = `force arrows: 1 N = ${(scene.force_scale * 1000).toPrecision(3)} mm`;

  const state = { time: 0, factor: scene.exaggeration, playing: true, renders: 0 };

  function render() {
    controls.time.value = String(state.time);
    controls.timeText.textContent = `${state.time.toFixed(3)} s`;
    controls.exaggeration.value = String(state.factor);
    controls.exaggerationText.textContent = `${state.factor.toFixed(1)} x (max ${scene.max_exaggeration} x)`;
    for (const v of views) {
      for (const canvas of [v.canvas, v.plot]) {
        const [width, height] = [Math.round(canvas.clientWidth * devicePixelRatio), Math.round(canvas.clientHeight * devicePixelRatio)];
        if (canvas.width !== width || canvas.height !== height) [canvas.width, canvas.height] = [width, height];
      }
      const index = frameIndex(v.run.time, state.time);
      drawScene(v.canvas, v.run, v.run.frames[index], state.factor);
      drawPlot(v.plot, v.run, index);
      v.text.textContent = stateText(v.run, index);
    }
    state.renders += 1;
  }

  let last = null;
  function tick(now) {
    if (state.playing && last !== null) {
      state.time += ((now - last) / 1000) * Number(controls.speed.value);
      if (state.time > scene.duration) state.time = 0;
      render();
    }
    last = now;
    requestAnimationFrame(tick);
  }

  function setPlaying(playing) {
    state.playing = playing;
    controls.play.textContent = playing ? "Pause" : "Play";
  }
  controls.play.addEventListener("click", () => setPlaying(!state.playing));
  controls.time.addEventListener("input", () => {
    setPlaying(false);
    state.time = Number(controls.time.value);
    render();
  });
  controls.exaggeration.addEventListener("input", () => {
    state.factor = Number(controls.exaggeration.value);
    render();
  });
  let drag = null;
  for (const v of views) {
    v.canvas.addEventListener("pointerdown", (event) => {
      drag = [event.clientX, event.clientY];
      v.canvas.setPointerCapture(event.pointerId);
    });
    v.canvas.addEventListener("pointermove", (event) => {
      if (!drag) return;
      camera.azimuth -= (event.clientX - drag[0]) * 0.01;
      camera.elevation = Math.max(-1.5, Math.min(1.5, camera.elevation + (event.clientY - drag[1]) * 0.01));
      drag = [event.clientX, event.clientY];
      render();
    });
    v.canvas.addEventListener("pointerup", () => (drag = null));
    v.canvas.addEventListener("wheel", (event) => {
      event.preventDefault();
      camera.distance *= Math.exp(event.deltaY * 0.001);
      render();
    });
  }
  window.addEventListener("resize", render);

  // For tests and the console: the data, the drawing rule and the clock.
  window.softfingerViewer = {
    scene,
    drawnTip,
    frameIndex,
    time: () => state.time,
    exaggeration: () => state.factor,
    renders: () => state.renders,
    pause: () => setPlaying(false),
    setTime(t) {
      state.time = Math.max(0, Math.min(scene.duration, t));
      render();
    },
    setExaggeration(factor) {
      state.factor = Math.max(0, Math.min(scene.max_exaggeration, factor));
      render();
    },
  };
  render();
  requestAnimationFrame(tick);
})();
