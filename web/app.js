// The homotopath page: loads the WebAssembly planner (homotopath.js + homotopath.wasm,
// built by scripts/build-web.sh), shows a map, its obstacle models and the planned path,
// and replans while obstacles, start and goal are dragged.
//
// The planner is called through one function, hp_plan(map JSON, name, overrides JSON,
// repeat) -> answer JSON (web/src/web_api.hpp); the page never computes a path itself.
'use strict';

(function () {
  const SVG_NS = 'http://www.w3.org/2000/svg';
  const VIRIDIS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  const LEG_COLOURS = ['#0072b2', '#e69f00', '#009e73', '#cc79a7', '#56b4e9', '#d55e00', '#f0e442'];

  const $ = (id) => document.getElementById(id);
  const canvas = $('canvas');

  const state = {
    planner: null,       // hp_plan through cwrap
    map: null,           // the map being shown, as a JSON object (null: text that is not JSON)
    text: '',            // the text planned last (the file's own text until the map is edited)
    name: '<map>',       // names the map in error messages
    mode: 'map',         // 'map' (the map's own planner.mode), 'auto' or 'paper'
    answer: null,        // hp_plan's last answer
    callMs: 0,           // the last hp_plan call, JSON in and out included (performance.now)
    plans: 0,            // plans run since the page loaded
    view: null,          // {x0, y0, x1, y1}: the world box shown; fixed while dragging
    drag: null,          // {kind, index, dx, dy}
    selected: -1,        // the obstacle shown in "Selected obstacle"
    pending: false,      // a replan is scheduled for the next frame
    startup: null,       // {loadMs, firstPlanMs, firstPlanOwnMs, firstCallMs, warmPlans, warmMs}
    bench: null,         // what "Time it" measured on the map shown
    maps: [],            // the shipped maps (maps/index.json)
  };

  // ---- The planner ---------------------------------------------------------------------

  function overridesJson() {
    return state.mode === 'map' ? '[]' : JSON.stringify(['mode=' + state.mode]);
  }

  // Plans `text` once and returns hp_plan's answer, timing the call.
  function callPlanner(text, repeat) {
    const begin = performance.now();
    const raw = state.planner(text, state.name, overridesJson(), repeat || 1);
    const answer = JSON.parse(raw);
    state.callMs = performance.now() - begin;
    state.plans += repeat || 1;
    return answer;
  }

  function replan() {
    state.pending = false;
    if (!state.planner) return;
    if (state.map) state.text = JSON.stringify(state.map, null, 1);
    state.answer = callPlanner(state.text, 1);
    render();
  }

  // Replans at the next frame: a drag moves the mouse many times a frame.
  function scheduleReplan() {
    if (state.pending) return;
    state.pending = true;
    requestAnimationFrame(replan);
  }

  // Shows a map from its text (a file, a shipped map, the text box): the text itself is
  // planned, so that the path is the one `homotopath plan FILE` gives.
  function loadMapText(text, name) {
    state.name = name || '<map>';
    state.text = text;
    try {
      state.map = JSON.parse(text);
      if (typeof state.map !== 'object' || state.map === null || Array.isArray(state.map)) {
        state.map = null;
      }
    } catch (e) {
      state.map = null;  // the planner's reader names the line and column
    }
    state.selected = -1;
    state.bench = null;  // "Time it" timed the previous map
    state.view = state.map ? viewBox(state.map) : null;
    state.answer = callPlanner(text, 1);
    $('map-text').value = text;
    render();
    return state.answer;
  }

  async function loadShippedMap(file) {
    const response = await fetch('maps/' + file);
    if (!response.ok) throw new Error('maps/' + file + ': HTTP ' + response.status);
    return loadMapText(await response.text(), 'maps/' + file);
  }

  function newMap() {
    const map = {
      name: 'new map',
      start: [2, 2], goal: [18, 18],
      robot_radius: 0.25,
      bounds: {min: [0, 0], max: [20, 20]},
      obstacles: [{type: 'circle', center: [10, 10], radius: 2}],
      planner: {mode: 'auto'},
    };
    $('map-select').value = '';
    return loadMapText(JSON.stringify(map, null, 1), 'new map');
  }

  // ---- Geometry ------------------------------------------------------------------------

  const finite = (v) => typeof v === 'number' && Number.isFinite(v);
  const isPoint = (p) => Array.isArray(p) && p.length === 2 && finite(p[0]) && finite(p[1]);

  function rectangleCorners(o) {
    const a = (o.angle_deg || 0) * Math.PI / 180, c = Math.cos(a), s = Math.sin(a);
    const hw = o.size[0] / 2, hh = o.size[1] / 2;
    return [[-hw, -hh], [hw, -hh], [hw, hh], [-hw, hh]].map(([u, v]) =>
      [o.center[0] + c * u - s * v, o.center[1] + s * u + c * v]);
  }

  // Points of |u/alpha|^(2 eta) + |v/beta|^(2 eta) = 1 (eq. 6), rotated and shifted.
  function superEllipsePoints(m, count) {
    const a = m.angle_deg * Math.PI / 180, c = Math.cos(a), s = Math.sin(a);
    const root = 1 / Math.max(1, m.eta);
    const signedPow = (x) => Math.sign(x) * Math.pow(Math.abs(x), root);
    const points = [];
    for (let i = 0; i < count; ++i) {
      const t = 2 * Math.PI * i / count;
      const u = m.alpha * signedPow(Math.cos(t)), v = m.beta * signedPow(Math.sin(t));
      points.push([m.center[0] + c * u - s * v, m.center[1] + s * u + c * v]);
    }
    return points;
  }

  function wellFormed(o) {
    if (!o || !isPoint(o.center)) return false;
    if (o.type === 'circle') return finite(o.radius) && o.radius > 0;
    if (o.type === 'rectangle') return isPoint(o.size) && o.size[0] > 0 && o.size[1] > 0;
    return false;
  }

  // The world box to show: the bounds, or else everything in the map, with a margin.
  function viewBox(map) {
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const add = (x, y, r) => {
      x0 = Math.min(x0, x - r); y0 = Math.min(y0, y - r);
      x1 = Math.max(x1, x + r); y1 = Math.max(y1, y + r);
    };
    const b = map.bounds;
    if (b && isPoint(b.min) && isPoint(b.max) && b.min[0] < b.max[0] && b.min[1] < b.max[1]) {
      add(b.min[0], b.min[1], 0);
      add(b.max[0], b.max[1], 0);
    } else {
      if (isPoint(map.start)) add(map.start[0], map.start[1], 0);
      if (isPoint(map.goal)) add(map.goal[0], map.goal[1], 0);
      for (const o of Array.isArray(map.obstacles) ? map.obstacles : []) {
        if (!wellFormed(o)) continue;
        const reach = o.type === 'circle' ? o.radius : Math.hypot(o.size[0], o.size[1]) / 2;
        add(o.center[0], o.center[1], reach);
      }
    }
    if (!(x0 < x1) || !(y0 < y1)) {
      if (!(x0 <= x1)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
      const half = Math.max(x1 - x0, y1 - y0, 1) / 2, cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
      x0 = cx - half; x1 = cx + half; y0 = cy - half; y1 = cy + half;
    }
    const margin = 0.04 * Math.max(x1 - x0, y1 - y0);
    return {x0: x0 - margin, y0: y0 - margin, x1: x1 + margin, y1: y1 + margin};
  }

  // ---- Drawing -------------------------------------------------------------------------

  function viridis(t) {
    const x = Math.min(1, Math.max(0, t)) * (VIRIDIS.length - 1);
    const i = Math.min(VIRIDIS.length - 2, Math.floor(x)), f = x - i;
    const c = VIRIDIS[i].map((v, k) => Math.round(v + f * (VIRIDIS[i + 1][k] - v)));
    return `rgb(${c[0]},${c[1]},${c[2]})`;
  }

  // The legs of a path (auto mode joins several homotopy curves): lambda runs from 0 to 1
  // along each leg, the joint between two legs is the one point before the end where
  // lambda is exactly 1 (the next leg goes on from there at lambda 0), while inside a leg
  // lambda may fall back a little where the curve turns. Returns [first, last] point
  // indices per leg (neighbours share the joint), or one leg when `count` is 1 or the
  // joints found do not number count - 1.
  function legsOf(lambda, count) {
    const whole = lambda.length > 0 ? [[0, lambda.length - 1]] : [];
    if (!(count > 1)) return whole;
    const legs = [];
    let first = 0;
    for (let i = 1; i + 1 < lambda.length; ++i) {
      if (lambda[i] === 1 && lambda[i + 1] < 1) {
        legs.push([first, i]);
        first = i;
      }
    }
    legs.push([first, lambda.length - 1]);
    return legs.length === count ? legs : whole;
  }

  const num = (x) => (Number.isFinite(x) ? +x.toPrecision(12) : 0);
  const pts = (list) => list.map((p) => num(p[0]) + ',' + num(p[1])).join(' ');
  const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'})[c]);

  function fmt(x, digits) {
    if (x === null || x === undefined) return '–';
    if (!Number.isFinite(x)) return String(x);
    return (+x.toPrecision(digits || 4)).toString();
  }

  function render() {
    const v = state.view || {x0: 0, y0: 0, x1: 1, y1: 1};
    const size = Math.max(v.x1 - v.x0, v.y1 - v.y0);
    canvas.setAttribute('viewBox', `${num(v.x0)} ${num(v.y0)} ${num(v.x1 - v.x0)} ${num(v.y1 - v.y0)}`);
    const flip = num(v.y0 + v.y1);
    const parts = [`<g id="world" transform="matrix(1 0 0 -1 0 ${flip})">`];
    const labels = [];  // text, drawn unflipped
    const map = state.map;
    const answer = state.answer && state.answer.ok ? state.answer : null;
    const result = answer ? answer.result : null;
    const paper = result ? result.parameters.mode === 'paper' : false;

    if (map && map.bounds && isPoint(map.bounds.min) && isPoint(map.bounds.max)) {
      const b = map.bounds;
      parts.push(`<rect class="bounds" x="${num(b.min[0])}" y="${num(b.min[1])}" width="${num(b.max[0] - b.min[0])}" height="${num(b.max[1] - b.min[1])}" fill="#fff" stroke="#404040" stroke-width="1.5" vector-effect="non-scaling-stroke"/>`);
    }
    const obstacles = map && Array.isArray(map.obstacles) ? map.obstacles : [];
    obstacles.forEach((o, i) => {
      if (!wellFormed(o)) return;
      const selected = i === state.selected ? ' stroke="#000" stroke-width="2.5"' : ' stroke="#6b6b6b" stroke-width="1"';
      const common = `class="obstacle draggable" data-kind="obstacle" data-index="${i}" fill="#9e9e9e"${selected} vector-effect="non-scaling-stroke"`;
      if (o.type === 'circle') {
        parts.push(`<circle ${common} cx="${num(o.center[0])}" cy="${num(o.center[1])}" r="${num(o.radius)}"/>`);
      } else {
        parts.push(`<polygon ${common} points="${pts(rectangleCorners(o))}"/>`);
      }
    });

    if (answer && $('show-model').checked) {
      answer.model.forEach((m, i) => {
        const colour = paper ? (m.repulsion > 0 ? 'var(--positive)' : m.repulsion < 0 ? 'var(--negative)' : '#888') : 'var(--model)';
        const dash = paper ? '' : ' stroke-dasharray="5 3"';
        const attrs = `class="model" data-index="${i}" fill="none" stroke="${colour}" stroke-width="1.5"${dash} vector-effect="non-scaling-stroke" pointer-events="none"`;
        if (m.type === 'circle') {
          parts.push(`<circle ${attrs} cx="${num(m.center[0])}" cy="${num(m.center[1])}" r="${num(m.radius)}"/>`);
        } else {
          parts.push(`<polygon ${attrs} points="${pts(superEllipsePoints(m, 96))}"/>`);
        }
        if (paper) {
          const sign = m.repulsion > 0 ? '+' : m.repulsion < 0 ? '−' : '0';
          labels.push(`<text class="repulsion-sign" x="${num(m.center[0])}" y="${num(flip - m.center[1])}" font-size="${num(size * 0.035)}" fill="${colour}" text-anchor="middle" dominant-baseline="central" pointer-events="none">${sign}</text>`);
        }
      });
    }

    let legs = [];
    if (result && result.path.length > 1) {
      const path = result.path, lambda = result.lambda;
      const dash = result.status === 'success' ? '' : ' stroke-dasharray="6 4"';
      for (let i = 0; i + 1 < path.length; ++i) {
        // A leg's first segment starts at lambda 0, at the joint where the last one ended.
        const restart = lambda[i] === 1 && lambda[i + 1] < 1;
        const t = ((restart ? 0 : lambda[i]) + lambda[i + 1]) / 2;
        parts.push(`<line class="path-segment" x1="${num(path[i][0])}" y1="${num(path[i][1])}" x2="${num(path[i + 1][0])}" y2="${num(path[i + 1][1])}" stroke="${viridis(t)}" stroke-width="3.5" stroke-linecap="round"${dash} vector-effect="non-scaling-stroke" pointer-events="none"/>`);
      }
      legs = legsOf(lambda, result.stats.legs);
      if ($('show-legs').checked && legs.length > 1) {
        legs.forEach(([first, last], k) => {
          if (k > 0) {
            const p = path[first];
            parts.push(`<circle class="leg-joint" cx="${num(p[0])}" cy="${num(p[1])}" r="${num(size * 0.006)}" fill="#fff" stroke="#222" stroke-width="1.5" vector-effect="non-scaling-stroke" pointer-events="none"/>`);
          }
          const mid = path[Math.floor((first + last) / 2)];
          labels.push(`<text class="leg-label" x="${num(mid[0] + size * 0.012)}" y="${num(flip - mid[1] - size * 0.012)}" font-size="${num(size * 0.025)}" fill="${LEG_COLOURS[k % LEG_COLOURS.length]}" stroke="#fff" stroke-width="${num(size * 0.004)}" paint-order="stroke" pointer-events="none">${k + 1}</text>`);
        });
      }
    }

    const marker = size * 0.012;
    if (map && isPoint(map.start)) {
      const s = map.start;
      parts.push(`<circle id="start" class="draggable" data-kind="start" cx="${num(s[0])}" cy="${num(s[1])}" r="${num(marker)}" fill="#009e73" stroke="#1a1a1a" stroke-width="1.5" vector-effect="non-scaling-stroke"/>`);
    }
    if (map && isPoint(map.goal)) {
      const g = map.goal, d = marker * 1.35;
      parts.push(`<polygon id="goal" class="draggable" data-kind="goal" points="${pts([[g[0], g[1] - d], [g[0] + d, g[1]], [g[0], g[1] + d], [g[0] - d, g[1]]])}" fill="#d62728" stroke="#1a1a1a" stroke-width="1.5" vector-effect="non-scaling-stroke"/>`);
    }
    parts.push('</g>');
    parts.push(...labels);
    canvas.innerHTML = parts.join('');
    renderPanel(legs);
  }

  function renderPanel(legs) {
    const answer = state.answer;
    const error = $('error');
    if (!answer || !answer.ok) {
      error.hidden = !answer;
      error.textContent = answer ? answer.error : '';
      $('status').textContent = answer ? 'map refused' : 'loading…';
      $('status').dataset.status = 'error';
      $('detail').textContent = '';
      $('summary').innerHTML = `<tr><td>plans run</td><td id="plans">${state.plans}</td></tr>`;
      $('legs').innerHTML = '';
      $('attempts').innerHTML = '';
      $('model-note').textContent = '';
      renderSelected();
      return;
    }
    error.hidden = true;
    error.textContent = '';
    const r = answer.result;
    $('status').textContent = `${r.status} (${r.reason})`;
    $('status').dataset.status = r.status;
    $('detail').textContent = r.detail;
    const rows = [
      ['mode', r.parameters.mode],
      ['length', fmt(r.length, 6)],
      ['min clearance', fmt(r.min_clearance, 4)],
      ['steps', r.stats.steps],
      ['Newton iterations', r.stats.newton_iterations],
      ['legs', r.stats.legs],
      // Without cross-origin isolation the browser's clock ticks in steps of 0.1 ms.
      ['plan time', `<span id="plan-ms">${r.stats.time_ms === 0 && !self.crossOriginIsolated ? '&lt; 0.1' : fmt(r.stats.time_ms, 3)}</span> ms (the planner's clock)`],
      ['call time', `${fmt(state.callMs, 3)} ms (JSON in and out)`],
      ['checked', answer.verified ? 'path passes the exact check' : esc(answer.check || 'no path')],
      ['plans run', `<span id="plans">${state.plans}</span>`],
    ];
    if (state.bench) rows.push(['timed', state.bench]);
    $('summary').innerHTML = rows.map(([k, v]) => `<tr><td>${esc(k)}</td><td>${typeof v === 'string' && v.startsWith('<') ? v : esc(v)}</td></tr>`).join('');
    $('legs').innerHTML = legs.map(([first, last], k) =>
      `<li><span class="dot" style="background:${LEG_COLOURS[k % LEG_COLOURS.length]}"></span>points ${first}–${last}, λ ${k === 0 ? fmt(r.lambda[first], 3) : 0} → ${fmt(r.lambda[last], 3)}</li>`).join('');
    $('attempts').innerHTML = r.attempts.length === 0
      ? '<tr><td>one curve (paper mode, or auto mode\'s straight leg)</td></tr>'
      : '<tr><th>leg traced</th><th>ended</th><th>steps</th><th>at ms</th></tr>' + r.attempts.map((a) =>
        `<tr><td>${esc(a.what)}</td><td>${esc(a.reason)}</td><td>${a.steps}</td><td>${fmt(a.time_ms, 3)}</td></tr>`).join('');
    $('model-note').textContent = r.parameters.mode === 'paper'
      ? 'Paper mode: each model is coloured by the sign of its repulsion p_i (eq. 4), which sets the side the curve passes it on.'
      : 'Auto mode: the models (dashed); the repulsions are chosen per leg.';
    renderSelected();
  }

  function renderSelected() {
    const box = $('selected');
    const o = state.map && Array.isArray(state.map.obstacles) ? state.map.obstacles[state.selected] : null;
    if (!o || !wellFormed(o)) {
      box.textContent = 'click an obstacle';
      return;
    }
    const field = (key, value, step) =>
      `<label>${key}<input data-key="${key}" type="number" step="${step}" value="${num(value)}"></label>`;
    let html = `<p>obstacles[${state.selected}]: ${o.type}</p>`;
    if (o.type === 'circle') {
      html += field('radius', o.radius, 'any');
    } else {
      html += field('width', o.size[0], 'any') + field('height', o.size[1], 'any') + field('angle_deg', o.angle_deg || 0, 5);
    }
    html += field('repulsion', o.repulsion === undefined ? '' : o.repulsion, 'any');
    if (box.dataset.index !== String(state.selected) || !box.querySelector('input')) {
      box.innerHTML = html;
      box.dataset.index = String(state.selected);
    }
  }

  function onSelectedInput(event) {
    const input = event.target;
    const o = state.map && state.map.obstacles[state.selected];
    if (!o || !input.dataset.key) return;
    const value = input.value === '' ? undefined : Number(input.value);
    switch (input.dataset.key) {
      case 'radius': o.radius = value; break;
      case 'width': o.size[0] = value; break;
      case 'height': o.size[1] = value; break;
      case 'angle_deg': o.angle_deg = value; break;
      case 'repulsion': if (value === undefined) delete o.repulsion; else o.repulsion = value; break;
    }
    scheduleReplan();
    $('map-text').value = JSON.stringify(state.map, null, 1);
  }

  // ---- Pointer -------------------------------------------------------------------------

  function toWorld(event) {
    const g = $('world');
    const point = canvas.createSVGPoint();
    point.x = event.clientX;
    point.y = event.clientY;
    const p = point.matrixTransform(g.getScreenCTM().inverse());
    return [p.x, p.y];
  }

  // For tests and tools: the page coordinates of a world point.
  function worldToClient(x, y) {
    const g = $('world');
    const point = canvas.createSVGPoint();
    point.x = x;
    point.y = y;
    const p = point.matrixTransform(g.getScreenCTM());
    return {x: p.x, y: p.y};
  }

  function tool() {
    return document.querySelector('input[name="tool"]:checked').value;
  }

  function onPointerDown(event) {
    if (!state.map || !$('world')) return;
    const p = toWorld(event);
    const target = event.target.closest('[data-kind]');
    const kind = target ? target.dataset.kind : null;
    const index = target && kind === 'obstacle' ? Number(target.dataset.index) : -1;
    const size = Math.max(state.view.x1 - state.view.x0, state.view.y1 - state.view.y0);
    const round = (x) => +x.toPrecision(6);
    if (!Array.isArray(state.map.obstacles)) state.map.obstacles = [];
    switch (tool()) {
      case 'circle':
        state.map.obstacles.push({type: 'circle', center: [round(p[0]), round(p[1])], radius: round(size * 0.04)});
        state.selected = state.map.obstacles.length - 1;
        break;
      case 'rectangle':
        state.map.obstacles.push({type: 'rectangle', center: [round(p[0]), round(p[1])], size: [round(size * 0.12), round(size * 0.06)], angle_deg: 0});
        state.selected = state.map.obstacles.length - 1;
        break;
      case 'delete':
        if (index < 0) return;
        state.map.obstacles.splice(index, 1);
        state.selected = -1;
        break;
      default: {
        if (!kind) return;
        const at = kind === 'obstacle' ? state.map.obstacles[index].center : state.map[kind];
        state.drag = {kind, index, dx: at[0] - p[0], dy: at[1] - p[1]};
        if (kind === 'obstacle') state.selected = index;
        canvas.setPointerCapture(event.pointerId);
        canvas.classList.add('dragging');
        event.preventDefault();
        return;
      }
    }
    replan();
    $('map-text').value = state.text;
  }

  function onPointerMove(event) {
    if (!state.drag) return;
    const p = toWorld(event);
    const d = state.drag;
    const at = [p[0] + d.dx, p[1] + d.dy];
    if (d.kind === 'obstacle') state.map.obstacles[d.index].center = at;
    else state.map[d.kind] = at;
    scheduleReplan();
  }

  function onPointerUp(event) {
    if (!state.drag) return;
    onPointerMove(event);
    state.drag = null;
    canvas.classList.remove('dragging');
    if (canvas.hasPointerCapture(event.pointerId)) canvas.releasePointerCapture(event.pointerId);
    replan();
    $('map-text').value = state.text;
  }

  // ---- Timing --------------------------------------------------------------------------

  const median = (list) => {
    const s = list.slice().sort((a, b) => a - b);
    const n = s.length;
    return n === 0 ? NaN : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
  };

  // Times the current map the way a drag plans it: `warm` untimed calls, then `calls`
  // calls of one plan each. Returns the planner's own time of each plan
  // (PlanStats::time_ms) and the wall time of each whole call (map JSON in, answer JSON
  // out and parsed). The browser coarsens both clocks (to 0.1 ms) unless the page is
  // cross-origin isolated (served with COOP and COEP headers).
  function benchmark(calls, warm) {
    calls = calls || 200;
    if (warm === undefined) warm = 50;
    for (let i = 0; i < warm; ++i) state.planner(state.text, state.name, overridesJson(), 1);
    const planMs = [], callMs = [];
    let answer = null;
    for (let i = 0; i < calls; ++i) {
      const begin = performance.now();
      answer = JSON.parse(state.planner(state.text, state.name, overridesJson(), 1));
      callMs.push(performance.now() - begin);
      if (!answer.ok) return {ok: false, error: answer.error};
      planMs.push(answer.runs_ms[0]);
    }
    state.plans += warm + calls;
    return {
      ok: true, calls, warm, plan_median_ms: median(planMs), call_median_ms: median(callMs),
      plan_ms: planMs, call_ms: callMs, isolated: self.crossOriginIsolated === true,
    };
  }

  // Plans `text` `plans` times in both modes, a few milliseconds at a time between
  // frames, pausing while something is dragged; the answers are dropped.
  function warmInBackground(text, name, plans) {
    const modes = ['["mode=auto"]', '["mode=paper"]'];
    let done = 0;
    const chunk = () => {
      if (!state.drag) {
        const begin = performance.now();
        while (done < plans && performance.now() - begin < 6) {
          state.planner(text, name, modes[done % 2], 1);
          ++done;
        }
      }
      if (done < plans) setTimeout(chunk, 0);
      else state.startup.backgroundPlans = done;
    };
    setTimeout(chunk, 0);
  }

  // ---- Start ---------------------------------------------------------------------------

  async function start() {
    const t0 = performance.now();
    // The page hands the module its bytes itself (Module.wasmBinary): the loader of
    // Debian's emscripten 3.1.6 would otherwise fetch a path that Node's fetch refuses,
    // and this way the page controls the request and its error message.
    const response = await fetch('homotopath.wasm');
    if (!response.ok) throw new Error('homotopath.wasm: HTTP ' + response.status);
    const bytes = new Uint8Array(await response.arrayBuffer());
    const module = await createHomotopath({wasmBinary: bytes});
    state.planner = module.cwrap('hp_plan', 'string', ['string', 'string', 'string', 'number']);
    const buildInfo = module.ccall('hp_build_info', 'string', [], []);
    const loadMs = performance.now() - t0;

    const list = await fetch('maps/index.json');
    state.maps = list.ok ? await list.json() : [];
    const select = $('map-select');
    select.innerHTML = '<option value="">(drawn or opened)</option>' +
      state.maps.map((f) => `<option value="${esc(f)}">${esc(f.replace(/\.json$/, ''))}</option>`).join('');
    const wanted = new URLSearchParams(location.search).get('map');
    const first = state.maps.includes(wanted) ? wanted : state.maps.includes('paper-indoor-1.json') ? 'paper-indoor-1.json' : state.maps[0];

    if (first) {
      select.value = first;
      const tFirst = performance.now();
      await loadShippedMap(first);
      const firstPlanMs = performance.now() - tFirst;
      const firstPlanOwnMs = state.answer && state.answer.ok ? state.answer.runs_ms[0] : NaN;
      const firstCallMs = state.callMs;
      // The engine compiles each function with its fast baseline compiler when it first
      // runs and optimises it only once it has run hot; the first plans run in baseline
      // code, 10-50 x slower. A few dozen plans of the first map at load, and then, in
      // the background, a few hundred more in both modes, bring the planner to its
      // optimised code before and while the user starts dragging.
      const tWarm = performance.now();
      const warmPlans = 40;
      callPlanner(state.text, warmPlans);
      state.startup = {loadMs, firstPlanMs, firstPlanOwnMs, firstCallMs, warmPlans, warmMs: performance.now() - tWarm};
      state.answer = callPlanner(state.text, 1);
      render();
      warmInBackground(state.text, state.name, 600);
    } else {
      newMap();
    }
    const s = state.startup;
    $('footer').textContent = `planner: ${buildInfo}; module loaded in ${fmt(loadMs, 3)} ms` +
      (s ? `; first map read and planned in ${fmt(s.firstPlanMs, 3)} ms (plan ${fmt(s.firstPlanOwnMs, 3)} ms, in code not yet optimised), then ${s.warmPlans} warm-up plans in ${fmt(s.warmMs, 3)} ms` : '') +
      (self.crossOriginIsolated ? '; fine-grained clock' : '; the browser\'s clock is coarsened to ~0.1 ms here');
    document.body.dataset.ready = 'true';
  }

  $('map-select').addEventListener('change', (e) => { if (e.target.value) loadShippedMap(e.target.value); });
  $('new-map').addEventListener('click', newMap);
  $('map-file').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (!file) return;
    $('map-select').value = '';
    loadMapText(await file.text(), file.name);
    e.target.value = '';
  });
  $('mode-select').addEventListener('change', (e) => { state.mode = e.target.value; state.bench = null; replan(); });
  $('show-model').addEventListener('change', render);
  $('show-legs').addEventListener('change', render);
  $('map-apply').addEventListener('click', () => {
    $('map-select').value = '';
    loadMapText($('map-text').value, 'map text');
  });
  $('selected').addEventListener('input', onSelectedInput);
  $('bench').addEventListener('click', () => {
    const b = benchmark(200, 50);
    state.bench = b.ok ? `plan ${fmt(b.plan_median_ms, 3)} ms, call ${fmt(b.call_median_ms, 3)} ms (medians of ${b.calls})` : b.error;
    state.answer = callPlanner(state.text, 1);
    render();
  });
  canvas.addEventListener('pointerdown', onPointerDown);
  canvas.addEventListener('pointermove', onPointerMove);
  canvas.addEventListener('pointerup', onPointerUp);
  canvas.addEventListener('pointercancel', onPointerUp);

  // What the browser tests and the speed comparison (web/test, web/bench.mjs) use.
  window.homotopathPage = {
    state, loadMapText, loadShippedMap, newMap, benchmark, worldToClient,
    setMode: (mode) => { state.mode = mode; $('mode-select').value = mode; replan(); return state.answer; },
    ready: start().catch((e) => {
      $('status').textContent = 'the planner did not load';
      $('error').hidden = false;
      $('error').textContent = String(e && e.message ? e.message : e);
      document.body.dataset.ready = 'failed';
      throw e;
    }),
  };
})();
