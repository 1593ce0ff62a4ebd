/* jacob report: tree highlighting and a small canvas 3-D viewer (no library, no network). */
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('jacob-data').textContent);
  var COLOURS = { revolute: '#e67e22', continuous: '#e67e22', prismatic: '#2ca02c' };
  var ELLIPSOID = '#8e44ad';

  // ----- kinematic tree: the chosen frame's supporting joints ------------------------------
  function highlight(index) {
    var frame = data.frames[index];
    var chain = {};
    (frame.inspect.chain || []).forEach(function (name) { chain[name] = true; });
    document.querySelectorAll('svg.tree .edge').forEach(function (edge) {
      edge.classList.toggle('on-chain', !!chain[edge.getAttribute('data-joint')]);
    });
    document.querySelectorAll('svg.tree .node').forEach(function (node) {
      node.classList.toggle('frame', node.getAttribute('data-link') === frame.frame.name);
    });
  }
  var select = document.getElementById('tree-frame');
  if (select) {
    select.addEventListener('change', function () { highlight(Number(select.value)); });
    highlight(0);
  }

  // ----- 3-D viewer ----------------------------------------------------------------------------
  var view = { yaw: -0.7, pitch: 0.35, zoom: 1 };
  var groups = [];

  function layersOf(canvas) {
    var key = canvas.getAttribute('data-figure');
    if (key === 'diff') {
      return [{ figure: data.diff.figures[0], style: 'old' }, { figure: data.diff.figures[1], style: 'new' }];
    }
    return [{ figure: data.figures[Number(key)], style: 'new' }];
  }

  function bounds(layers) {
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    layers.forEach(function (layer) {
      layer.figure.positions.forEach(function (p) {
        for (var k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
      });
    });
    var centre = [0, 1, 2].map(function (k) { return (lo[k] + hi[k]) / 2; });
    var extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.1);
    return { centre: centre, extent: extent, floor: lo[2] };
  }

  function largestAxis(layers) {
    var largest = 0;
    layers.forEach(function (layer) {
      layer.figure.ellipsoids.forEach(function (e) {
        e.axes.forEach(function (a) { largest = Math.max(largest, Math.hypot(a[0], a[1], a[2])); });
      });
    });
    return largest;
  }

  function project(group, p) {
    var c = group.box.centre, x = p[0] - c[0], y = p[1] - c[1], z = p[2] - c[2];
    var cy = Math.cos(view.yaw), sy = Math.sin(view.yaw), cp = Math.cos(view.pitch), sp = Math.sin(view.pitch);
    var x1 = cy * x - sy * y, y1 = sy * x + cy * y;
    var z2 = cp * z - sp * y1;
    var s = group.scale * view.zoom;
    return [group.canvas.width / 2 + s * x1, group.canvas.height / 2 - s * z2];
  }

  function line(ctx, group, a, b) {
    var p = project(group, a), q = project(group, b);
    ctx.beginPath(); ctx.moveTo(p[0], p[1]); ctx.lineTo(q[0], q[1]); ctx.stroke();
  }

  function drawEllipsoid(ctx, group, e) {
    var k = group.ellipsoidScale;
    ctx.strokeStyle = ELLIPSOID; ctx.lineWidth = 1.3; ctx.setLineDash([]);
    [[0, 1], [1, 2], [0, 2]].forEach(function (pair) {
      var a = e.axes[pair[0]], b = e.axes[pair[1]];
      ctx.beginPath();
      for (var i = 0; i <= 48; i++) {
        var t = 2 * Math.PI * i / 48, ct = Math.cos(t), st = Math.sin(t);
        var p = project(group, [0, 1, 2].map(function (j) { return e.center[j] + k * (a[j] * ct + b[j] * st); }));
        if (i === 0) { ctx.moveTo(p[0], p[1]); } else { ctx.lineTo(p[0], p[1]); }
      }
      ctx.stroke();
    });
    e.axes.forEach(function (a) {
      line(ctx, group, e.center, [0, 1, 2].map(function (j) { return e.center[j] + k * a[j]; }));
    });
  }

  function drawLayer(ctx, group, layer) {
    var figure = layer.figure, old = layer.style === 'old', tick = 0.06 * group.box.extent;
    ctx.setLineDash(old ? [5, 4] : []);
    figure.joints.forEach(function (joint) {
      ctx.strokeStyle = old ? '#9aa3ab' : (COLOURS[joint.type] || '#7f8c8d');
      ctx.lineWidth = old ? 2 : 3;
      line(ctx, group, figure.positions[joint.parent], figure.positions[joint.child]);
      if (joint.axis && !old) {
        var at = figure.positions[joint.child];
        ctx.lineWidth = 1.5;
        line(ctx, group, at, [0, 1, 2].map(function (j) { return at[j] + tick * joint.axis[j]; }));
      }
    });
    ctx.setLineDash([]);
    ctx.fillStyle = old ? '#9aa3ab' : '#34495e';
    figure.positions.forEach(function (p) {
      var s = project(group, p);
      ctx.beginPath(); ctx.arc(s[0], s[1], old ? 2 : 2.5, 0, 2 * Math.PI); ctx.fill();
    });
    if (!old) { figure.ellipsoids.forEach(function (e) { drawEllipsoid(ctx, group, e); }); }
  }

  function draw(group) {
    var ctx = group.canvas.getContext('2d'), box = group.box, r = 0.12 * box.extent;
    ctx.clearRect(0, 0, group.canvas.width, group.canvas.height);
    ctx.strokeStyle = '#e3e7eb'; ctx.lineWidth = 1; ctx.setLineDash([]);
    for (var i = -2; i <= 2; i++) {
      var d = i * box.extent / 4, c = box.centre;
      line(ctx, group, [c[0] + d, c[1] - box.extent / 2, box.floor], [c[0] + d, c[1] + box.extent / 2, box.floor]);
      line(ctx, group, [c[0] - box.extent / 2, c[1] + d, box.floor], [c[0] + box.extent / 2, c[1] + d, box.floor]);
    }
    ['#d62728', '#2ca02c', '#1f77b4'].forEach(function (colour, k) {
      var tip = [0, 0, 0]; tip[k] = r;
      ctx.strokeStyle = colour; ctx.lineWidth = 2; line(ctx, group, [0, 0, 0], tip);
    });
    group.layers.forEach(function (layer) { drawLayer(ctx, group, layer); });
    group.canvas.setAttribute('data-drawn', String(++group.draws));
  }

  function redraw() { groups.forEach(draw); }

  function setup(canvases) {
    if (!canvases.length) { return; }
    var layers = [];
    canvases.forEach(function (canvas) { layers = layers.concat(layersOf(canvas)); });
    var box = bounds(layers), largest = largestAxis(layers);
    var ellipsoidScale = largest > 0 ? 0.25 * box.extent / largest : 0;
    canvases.forEach(function (canvas) {
      var scale = 0.8 * Math.min(canvas.width, canvas.height) / box.extent;
      groups.push({ canvas: canvas, layers: layersOf(canvas), box: box, scale: scale,
                    ellipsoidScale: ellipsoidScale, draws: 0 });
    });
    return ellipsoidScale;
  }

  var mainScale = setup(Array.prototype.slice.call(document.querySelectorAll('canvas.viewer:not([data-figure="diff"])')));
  setup(Array.prototype.slice.call(document.querySelectorAll('canvas.viewer[data-figure="diff"]')));
  var label = document.querySelector('#figure .scale');
  if (label && mainScale) {
    label.textContent = 'Ellipsoid scale: 1 m/s per unit joint velocity is drawn as ' + mainScale.toPrecision(3) + ' m.';
  }
  groups.forEach(function (group) {
    var canvas = group.canvas, dragging = null;
    canvas.addEventListener('pointerdown', function (e) { dragging = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
    canvas.addEventListener('pointermove', function (e) {
      if (!dragging) { return; }
      view.yaw += (e.clientX - dragging[0]) * 0.01;
      view.pitch = Math.max(-1.5, Math.min(1.5, view.pitch + (e.clientY - dragging[1]) * 0.01));
      dragging = [e.clientX, e.clientY];
      redraw();
    });
    canvas.addEventListener('pointerup', function () { dragging = null; });
    canvas.addEventListener('wheel', function (e) {
      e.preventDefault();
      view.zoom = Math.max(0.2, Math.min(8, view.zoom * (e.deltaY < 0 ? 1.1 : 1 / 1.1)));
      redraw();
    }, { passive: false });
    canvas.addEventListener('dblclick', function () { view = { yaw: -0.7, pitch: 0.35, zoom: 1 }; redraw(); });
  });
  redraw();

  // ----- what rendered (read by the browser test) ------------------------------------------------
  function mark(section, ok) { if (section && ok) { section.setAttribute('data-rendered', '1'); } }
  mark(document.getElementById('summary'), document.querySelectorAll('#summary table').length > 0);
  mark(document.getElementById('tree'),
       document.querySelectorAll('svg.tree .node').length === data.inspect.tree.length);
  var drawn = function (scope) {
    var all = scope.querySelectorAll('canvas.viewer');
    return all.length > 0 && Array.prototype.every.call(all, function (c) { return c.getAttribute('data-drawn'); });
  };
  mark(document.getElementById('figure'), drawn(document.getElementById('figure')));
  document.querySelectorAll('section.frame').forEach(function (section) {
    var matrix = section.querySelectorAll('svg.heatmap .cell').length > 0 ||
                 section.querySelector('.jacobian .empty') !== null;
    mark(section, matrix &&
         section.querySelectorAll('[data-part]').length === 3);
  });
  mark(document.getElementById('findings'), true);
  var diff = document.getElementById('diff');
  if (diff) { mark(diff, drawn(diff)); }
  document.body.setAttribute('data-ready', '1');
})();
