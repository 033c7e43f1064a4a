// polywall's report player: every variant of a scenario side by side, in sync, on <canvas>.
// Data comes from script files beside the page (assets/*-player-data.js), each pushing one scenario onto
// window.polywall.data; nothing is fetched, so the page works from file://. The API, for tests and users:
//   window.polywall.players[name].seek(step) / play() / pause() / zoom(x0, y0, x1, y1) / reset()
//   .robotAt(x, y [, variant]) -> id or null / pin(id or null) / state() -> {step, view, pinned, ...}
// World to canvas (CSS px): the view always has the canvas's aspect, so
//   px = (x - view[0]) * width / (view[2] - view[0]),  py = (view[3] - y) * height / (view[3] - view[1]).
(function () {
  'use strict';
  var pw = (window.polywall = window.polywall || {});
  pw.data = pw.data || [];
  pw.players = pw.players || {};

  var COLOURS = {robot: '#1f56a0', tracked: '#d62728', pinned: '#e6007e', path: '#ff7f0e',
    obstacle: '#b0b0b0', outline: '#404040', background: '#ffffff'};
  var MIN_RADIUS_PX = 1.5, SQUARE_BELOW_PX = 2, PINNED_RADIUS_PX = 4, CLICK_SLOP_PX = 4, BANDS = 32;
  // Viridis at nine stops, interpolated between them: enough for a disc a few pixels wide.
  var VIRIDIS = [[68, 1, 84], [71, 45, 123], [59, 82, 139], [44, 114, 142], [33, 145, 140],
    [40, 174, 128], [94, 201, 98], [170, 220, 50], [253, 231, 37]];

  // The player's own styles, so it needs nothing from the page. The canvas's outline is outside its box:
  // a mouse event's offset from the box is the drawing's pixel.
  var CSS = '.pw-panels{display:flex;flex-wrap:wrap;gap:10px}.pw-panels figure{margin:0}' +
    '.pw-panels canvas{display:block;outline:1px solid #ccc;cursor:crosshair}' +
    '.pw-controls{display:flex;gap:6px;align-items:center;flex-wrap:wrap;margin:6px 0}' +
    '.pw-legend{padding:0 4px 0 44px;background:no-repeat left/40px 12px linear-gradient(to right,' +
    VIRIDIS.map(function (c) { return 'rgb(' + c.join(',') + ')'; }).join(',') + ')}.pw-legend:empty{display:none}' +
    '.pw-readout{font-family:"DejaVu Sans Mono",monospace;font-size:0.9em;min-height:1.4em}';

  function viridis(t) {
    var x = Math.min(Math.max(t, 0), 1) * (VIRIDIS.length - 1), i = Math.min(Math.floor(x), VIRIDIS.length - 2);
    var f = x - i, a = VIRIDIS[i], b = VIRIDIS[i + 1];
    return 'rgb(' + [0, 1, 2].map(function (k) { return Math.round(a[k] + f * (b[k] - a[k])); }).join(',') + ')';
  }

  function bytes(b64) {
    var s = atob(b64), out = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
    return out;
  }

  // Signed distance from (x, y) to one obstacle: negative inside (docs/model.md's s_i).
  function obstacleDistance(o, x, y) {
    if (o.circle) return Math.hypot(x - o.circle[0], y - o.circle[1]) - o.circle[2];
    var v = o.polygon, best = Infinity, inside = false;
    for (var i = 0, j = v.length - 1; i < v.length; j = i++) {
      var ax = v[j][0], ay = v[j][1], bx = v[i][0], by = v[i][1], dx = bx - ax, dy = by - ay;
      var t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy || 1)));
      best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
      if ((ay > y) !== (by > y) && x < ax + (y - ay) * dx / dy) inside = !inside;
    }
    return inside ? -best : best;
  }

  function el(tag, attrs, parent) {
    var e = document.createElement(tag);
    Object.keys(attrs || {}).forEach(function (k) { if (k === 'text') e.textContent = attrs[k]; else e.setAttribute(k, attrs[k]); });
    if (parent) parent.appendChild(e);
    return e;
  }

  function Player(root, d) {
    var self = this;
    this.d = d;
    this.frame = 0;
    this.pinned = null;
    this.playing = false;
    this.mode = 'plain';
    // Positions as int16 x, y pairs per robot per kept frame: world = origin + quantum * value.
    this.positions = d.variants.map(function (v) { return new Int16Array(bytes(v.positions).buffer); });
    this.colourData = {};
    Object.keys(d.colours || {}).forEach(function (name) {
      var c = d.colours[name];
      // A variant without this quantity (a contender without MPS, or without the filter) has null.
      self.colourData[name] = {max: c.max, values: c.values.map(function (v) { return v === null ? null : bytes(v); })};
    });
    this.build(root);
    this.reset();
  }

  Player.prototype.build = function (root) {
    var self = this, d = this.d;
    var bar = el('div', {'class': 'pw-controls'}, root);
    this.playButton = el('button', {type: 'button', text: 'play'}, bar);
    this.playButton.addEventListener('click', function () { if (self.playing) self.pause(); else self.play(); });
    this.slider = el('input', {type: 'range', min: 0, max: d.frames - 1, step: 1, value: 0, 'aria-label': 'step'}, bar);
    this.slider.addEventListener('input', function () { self.seek(Number(self.slider.value) * d.every); });
    this.stepLabel = el('span', {'class': 'pw-step'}, bar);
    el('label', {text: ' speed '}, bar);
    this.speed = el('select', {'aria-label': 'speed'}, bar);
    [0.25, 0.5, 1, 2, 4].forEach(function (s) { el('option', {value: s, text: s + '×'}, self.speed); });
    this.speed.value = '1';
    el('label', {text: ' colour '}, bar);
    this.modeSelect = el('select', {'aria-label': 'colour'}, bar);
    ['plain', 'speed'].concat(Object.keys(this.colourData)).forEach(function (m) {
      el('option', {value: m, text: m}, self.modeSelect);
    });
    this.modeSelect.addEventListener('change', function () { self.mode = self.modeSelect.value; self.draw(); });
    this.legend = el('span', {'class': 'pw-legend'}, bar);
    var resetButton = el('button', {type: 'button', text: 'reset view'}, bar);
    resetButton.addEventListener('click', function () { self.reset(); });
    if (d.zoom) {
      var zoomButton = el('button', {type: 'button', text: 'obstacles'}, bar);
      zoomButton.addEventListener('click', function () { self.zoom.apply(self, d.zoom); });
    }
    var panels = el('div', {'class': 'pw-panels'}, root);
    this.canvases = d.variants.map(function (v, i) {
      var fig = el('figure', {}, panels);
      var c = el('canvas', {'data-variant': v.name}, fig);
      el('figcaption', {text: v.name}, fig);
      self.listen(c, i);
      return c;
    });
    this.readout = el('p', {'class': 'pw-readout', text: 'Hover a robot for its distances; click to pin it.'}, root);
    this.layout();
  };

  // Canvas size: up to three panels share a row, more wrap into two rows (four as 2 x 2, six as 3 x 2);
  // the height follows the whole view's aspect.
  Player.prototype.layout = function () {
    var d = this.d, n = d.variants.length, cols = n <= 3 ? n : Math.ceil(n / 2);
    var w = Math.max(160, Math.floor(((this.canvases[0].parentNode.parentNode.clientWidth || 1200) - 10 * (cols - 1)) / cols));
    var h = Math.max(120, Math.round(w * (d.view[3] - d.view[1]) / (d.view[2] - d.view[0])));
    var dpr = window.devicePixelRatio || 1;
    this.width = w;
    this.height = h;
    this.canvases.forEach(function (c) {
      c.style.width = w + 'px';
      c.style.height = h + 'px';
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    });
  };

  Player.prototype.pixelsPerUnit = function () { return this.width / (this.view[2] - this.view[0]); };
  Player.prototype.toWorld = function (px, py) {
    var v = this.view, s = this.pixelsPerUnit();
    return [v[0] + px / s, v[3] - py / s];
  };

  Player.prototype.listen = function (c, variant) {
    var self = this, drag = null;
    function local(e) { var r = c.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; }
    c.addEventListener('wheel', function (e) {
      e.preventDefault();
      var p = local(e), w = self.toWorld(p[0], p[1]), f = Math.exp(e.deltaY * 0.002), v = self.view;
      self.setView([w[0] - (w[0] - v[0]) * f, w[1] - (w[1] - v[1]) * f, w[0] + (v[2] - w[0]) * f, w[1] + (v[3] - w[1]) * f]);
    }, {passive: false});
    c.addEventListener('mousedown', function (e) { drag = {start: local(e), view: self.view.slice(), moved: false}; });
    window.addEventListener('mousemove', function (e) {
      if (!drag) return;
      var p = local(e), dx = p[0] - drag.start[0], dy = p[1] - drag.start[1], s = self.pixelsPerUnit();
      if (Math.hypot(dx, dy) > CLICK_SLOP_PX) drag.moved = true;
      if (drag.moved) self.setView([drag.view[0] - dx / s, drag.view[1] + dy / s, drag.view[2] - dx / s, drag.view[3] + dy / s]);
    });
    window.addEventListener('mouseup', function (e) {
      if (!drag) return;
      var moved = drag.moved, p = local(e);
      drag = null;
      if (moved || e.target !== c) return;
      var w = self.toWorld(p[0], p[1]);
      self.pin(self.robotAt(w[0], w[1], variant));
    });
    c.addEventListener('mousemove', function (e) {
      if (drag) return;
      var p = local(e), w = self.toWorld(p[0], p[1]), id = self.robotAt(w[0], w[1], variant);
      if (id !== null) self.readout.textContent = self.describe(id, variant);
    });
  };

  // Robot `id`'s (1-based) world position in `variant` at kept frame f.
  Player.prototype.position = function (variant, f, id) {
    var d = this.d, q = this.positions[variant], k = (f * d.robots + id - 1) * 2;
    return [d.origin[0] + d.quantum * q[k], d.origin[1] + d.quantum * q[k + 1]];
  };

  Player.prototype.describe = function (id, variant) {
    var d = this.d, p = this.position(variant, this.frame, id), near = Infinity, wall = Infinity;
    for (var j = 1; j <= d.robots; ++j) {
      if (j === id) continue;
      var o = this.position(variant, this.frame, j);
      near = Math.min(near, Math.hypot(o[0] - p[0], o[1] - p[1]));
    }
    d.obstacles.forEach(function (o) { wall = Math.min(wall, obstacleDistance(o, p[0], p[1])); });
    return 'robot ' + id + ' (' + d.variants[variant].name + ', step ' + this.frame * d.every + '): closest neighbour ' +
      near.toFixed(3) + ', wall ' + (isFinite(wall) ? wall.toFixed(3) : 'none') + ' (from positions quantised to ' + d.quantum.toPrecision(2) + ')';
  };

  Player.prototype.radiusPx = function () { return Math.max(this.d.radius * this.pixelsPerUnit(), MIN_RADIUS_PX); };

  // The robot drawn at world (x, y) in `variant` (default 0): the nearest whose disc, one pixel wider, holds it.
  Player.prototype.robotAt = function (x, y, variant) {
    var v = variant || 0, best = null, reach = (this.radiusPx() + 1) / this.pixelsPerUnit(), bestD = reach;
    for (var id = 1; id <= this.d.robots; ++id) {
      var p = this.position(v, this.frame, id), dist = Math.hypot(p[0] - x, p[1] - y);
      if (dist <= bestD) { bestD = dist; best = id; }
    }
    return best;
  };

  // The view as asked, widened about its centre to the canvas's aspect.
  Player.prototype.setView = function (v) {
    var cx = (v[0] + v[2]) / 2, cy = (v[1] + v[3]) / 2, w = Math.abs(v[2] - v[0]), h = Math.abs(v[3] - v[1]);
    var aspect = this.width / this.height;
    if (w / h < aspect) w = h * aspect; else h = w / aspect;
    this.view = [cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2];
    this.draw();
  };

  Player.prototype.seek = function (step) {
    var d = this.d;
    this.frame = Math.min(d.frames - 1, Math.max(0, Math.round(step / d.every)));
    this.slider.value = this.frame;
    this.draw();
  };

  Player.prototype.play = function () {
    var self = this, last = null, carry = 0;
    if (this.playing) return;
    if (this.frame >= this.d.frames - 1) this.frame = 0;
    this.playing = true;
    this.playButton.textContent = 'pause';
    // 1x shows 100 steps a second, whatever S is.
    function tick(t) {
      if (!self.playing) return;
      if (last !== null) carry += (t - last) / 1000 * 100 * Number(self.speed.value) / self.d.every;
      last = t;
      var advance = Math.floor(carry);
      carry -= advance;
      if (advance > 0) self.seek((self.frame + advance) * self.d.every);
      if (self.frame >= self.d.frames - 1) { self.pause(); return; }
      requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
  };

  Player.prototype.pause = function () { this.playing = false; this.playButton.textContent = 'play'; };
  Player.prototype.zoom = function (x0, y0, x1, y1) { this.setView([x0, y0, x1, y1]); };
  Player.prototype.reset = function () { this.setView(this.d.view.slice()); };
  Player.prototype.pin = function (id) { this.pinned = id === undefined ? null : id; this.draw(); };

  Player.prototype.state = function () {
    var self = this;
    return {step: this.frame * this.d.every, frame: this.frame, every: this.d.every, view: this.view.slice(),
      pinned: this.pinned, playing: this.playing, mode: this.mode, modes: Array.prototype.map.call(this.modeSelect.options, function (o) { return o.value; }),
      canvas: [this.width, this.height], variants: this.d.variants.map(function (v) { return v.name; }),
      plain: this.d.variants.map(function (v, i) { return self.lacksMode(i); })};
  };

  // Whether `variant` lacks the current colour mode's quantity, and so is drawn plain.
  Player.prototype.lacksMode = function (variant) {
    var c = this.colourData[this.mode];
    return !!c && !c.values[variant];
  };

  // Each robot's colour band (0 .. BANDS-1) in the current mode, or null for plain.
  Player.prototype.bands = function (variant) {
    var d = this.d, f = this.frame, n = d.robots, out = new Uint8Array(n);
    if (this.mode === 'speed') {
      // Speed between this kept frame and the next (the last: the one before), in world units a step.
      var g = Math.min(f + 1, d.frames - 1), h = g === f ? Math.max(f - 1, 0) : f, q = this.positions[variant];
      var scale = d.quantum / ((g - h || 1) * d.every) / this.speedMax() * BANDS, a = h * n * 2, b = g * n * 2;
      for (var i = 0; i < n; ++i)
        out[i] = Math.min(BANDS - 1, Math.floor(Math.hypot(q[b + 2 * i] - q[a + 2 * i], q[b + 2 * i + 1] - q[a + 2 * i + 1]) * scale));
      return out;
    }
    var c = this.colourData[this.mode];
    if (!c || !c.values[variant]) return null;
    var values = c.values[variant];
    for (var k = 0; k < n; ++k) out[k] = Math.min(BANDS - 1, values[f * n + k] * BANDS >> 8);
    return out;
  };

  // The largest speed (world units a step) between kept frames of any variant, computed once.
  Player.prototype.speedMax = function () {
    if (this.topSpeed) return this.topSpeed;
    var d = this.d, n2 = d.robots * 2, top = 0;
    this.positions.forEach(function (q) {
      for (var k = n2; k < q.length; k += 2) top = Math.max(top, Math.hypot(q[k] - q[k - n2], q[k + 1] - q[k + 1 - n2]));
    });
    return (this.topSpeed = Math.max(top * d.quantum / d.every, 1e-12));
  };

  Player.prototype.draw = function () {
    var self = this;
    if (!this.view) return;
    this.canvases.forEach(function (c, i) { self.drawVariant(c, i); });
    this.stepLabel.textContent = ' step ' + this.frame * this.d.every + ' / ' + this.d.steps;
    var top = this.mode === 'speed' ? this.speedMax() : this.colourData[this.mode] && this.colourData[this.mode].max;
    this.legend.textContent = this.mode === 'plain' ? '' : this.mode === 'deadlock' ? 'dark: free, yellow: deadlocked' :
      '0 … ' + Number(top).toPrecision(3) + (this.mode === 'speed' ? ' units/step' : '');
  };

  Player.prototype.drawVariant = function (c, variant) {
    var d = this.d, g = c.getContext('2d'), s = this.pixelsPerUnit(), v = this.view, dpr = c.width / this.width;
    var self = this, r = this.radiusPx();
    function px(p) { return [(p[0] - v[0]) * s, (v[3] - p[1]) * s]; }
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = COLOURS.background;
    g.fillRect(0, 0, this.width, this.height);
    g.fillStyle = COLOURS.obstacle;
    g.strokeStyle = COLOURS.outline;
    g.lineWidth = 1.5;
    d.obstacles.forEach(function (o) {
      g.beginPath();
      if (o.circle) { var q = px(o.circle); g.arc(q[0], q[1], o.circle[2] * s, 0, 2 * Math.PI); }
      else o.polygon.forEach(function (p, k) { var q = px(p); if (k) g.lineTo(q[0], q[1]); else g.moveTo(q[0], q[1]); });
      g.closePath();
      g.fill();
      g.stroke();
    });
    var bands = this.bands(variant), n = d.robots, f = this.frame;
    var groups = bands ? BANDS : 1, q = this.positions[variant], base = f * n * 2;
    // A robot a few pixels wide is drawn as a square: it looks the same, and costs a fraction of a
    // disc's raster work (zoom in, and the discs come back).
    var square = r <= SQUARE_BELOW_PX;
    // world -> canvas folded into one multiply-add per coordinate: the loop runs N times a frame.
    var kx = d.quantum * s, ox = (d.origin[0] - v[0]) * s, ky = -d.quantum * s, oy = (v[3] - d.origin[1]) * s;
    for (var b = 0; b < groups; ++b) {
      g.beginPath();
      for (var i = 0; i < n; ++i) {
        if (bands && bands[i] !== b) continue;
        var x = q[base + 2 * i] * kx + ox, y = q[base + 2 * i + 1] * ky + oy;
        if (x < -r || y < -r || x > this.width + r || y > this.height + r) continue;
        if (square) { g.rect(x - r, y - r, 2 * r, 2 * r); continue; }
        g.moveTo(x + r, y);
        g.arc(x, y, r, 0, 2 * Math.PI);
      }
      g.fillStyle = bands ? viridis((b + 0.5) / BANDS) : COLOURS.robot;
      g.fill();
    }
    function disc(id, colour, radius) {
      var q = px(self.position(variant, f, id));
      g.beginPath();
      g.arc(q[0], q[1], radius, 0, 2 * Math.PI);
      g.fillStyle = colour;
      g.fill();
    }
    d.tracked.forEach(function (id) { disc(id, COLOURS.tracked, Math.max(r, 3)); });
    if (this.pinned !== null) {
      g.beginPath();
      for (var k = 0; k < d.frames; ++k) {
        var q = px(this.position(variant, k, this.pinned));
        if (k) g.lineTo(q[0], q[1]); else g.moveTo(q[0], q[1]);
      }
      g.strokeStyle = COLOURS.path;
      g.lineWidth = 2;
      g.stroke();
      disc(this.pinned, COLOURS.pinned, Math.max(r, PINNED_RADIUS_PX));
    }
    if (this.lacksMode(variant)) {
      // Its robots are plain because it has no such quantity, not because every value is 0.
      g.font = '12px "DejaVu Sans", sans-serif';
      g.textBaseline = 'top';
      var note = 'no ' + this.mode + ' here: plain colour', w = g.measureText(note).width;
      g.fillStyle = 'rgba(240,240,240,0.9)';
      g.fillRect(4, 4, w + 8, 18);
      g.fillStyle = COLOURS.outline;
      g.fillText(note, 8, 7);
    }
  };

  // Builds a player for every data file loaded so far, in the element each names.
  function start() {
    if (pw.data.length && !document.getElementById('pw-style')) el('style', {id: 'pw-style', text: CSS}, document.head);
    pw.data.forEach(function (d) {
      var root = document.getElementById(d.element);
      if (root && !pw.players[d.name]) pw.players[d.name] = new Player(root, d);
    });
  }
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start); else start();
})();
