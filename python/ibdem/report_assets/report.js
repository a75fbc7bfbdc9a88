// ibdem run report: the 3-D grain view with its time slider and the interactive time series.
// Plain JavaScript and <canvas>, no library; the data are the JSON of <script id="ibdem-data">.
// Test hooks (tests of python/ibdem): <body data-status data-errors data-frame data-grains>;
// the URL hash "#frame=K" (K an index, or "last") selects the frame on load.
"use strict";
(function () {
  var errors = 0;
  window.addEventListener("error", function () {
    errors += 1;
    document.body.setAttribute("data-errors", String(errors));
  });
  var D = JSON.parse(document.getElementById("ibdem-data").textContent);
  document.body.setAttribute("data-errors", "0");

  // ---- colour maps ---------------------------------------------------------------------
  var VIRIDIS = [[68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
                 [31, 158, 137], [53, 183, 121], [109, 205, 89], [180, 222, 44], [253, 231, 37]];
  function cmap(u) {
    if (!(u >= 0)) u = 0;
    if (u > 1) u = 1;
    var f = u * (VIRIDIS.length - 1), i = Math.min(Math.floor(f), VIRIDIS.length - 2), w = f - i;
    var a = VIRIDIS[i], b = VIRIDIS[i + 1];
    return "rgb(" + Math.round(a[0] + w * (b[0] - a[0])) + "," + Math.round(a[1] + w * (b[1] - a[1])) +
           "," + Math.round(a[2] + w * (b[2] - a[2])) + ")";
  }

  // ---- the 3-D view --------------------------------------------------------------------
  var view = {yaw: -0.6, pitch: 0.35, zoom: 1.0, frame: 0, colour: "speed"};
  var canvas = document.getElementById("view3d");
  var ctx = canvas.getContext("2d");
  var slider = document.getElementById("frame-slider");
  var label = document.getElementById("frame-label");
  var colourSel = document.getElementById("colour-by");
  var legend = document.getElementById("colour-legend");
  var F = D.frames, S = D.scale, C = D.centre, ext = D.extent;
  slider.max = String(Math.max(0, F.length - 1));

  function rot(p) {  // rotate about z (yaw) then about the screen's x axis (pitch)
    var x = p[0] - C[0], y = p[1] - C[1], z = p[2] - C[2];
    var cy = Math.cos(view.yaw), sy = Math.sin(view.yaw), cp = Math.cos(view.pitch), sp = Math.sin(view.pitch);
    var x1 = cy * x - sy * y, y1 = sy * x + cy * y;
    return [x1, cp * z - sp * y1, sp * z + cp * y1];  // screen x, screen y (up), depth (toward viewer)
  }
  function draw() {
    var w = canvas.width, h = canvas.height;
    var k = view.zoom * 0.9 * Math.min(w, h) / ext;
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, w, h);
    function px(q) { return [w / 2 + k * q[0], h / 2 - k * q[1]]; }
    // pipe wall: rings and generator lines
    ctx.strokeStyle = "rgba(90,90,90,0.35)";
    ctx.lineWidth = 1;
    D.pipe.forEach(function (line) {
      ctx.beginPath();
      for (var i = 0; i < line.length; i++) {
        var q = px(rot(line[i]));
        if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]);
      }
      ctx.stroke();
    });
    var fr = F[view.frame];
    var n = fr ? fr.x.length / 3 : 0;
    var items = [];
    var key = view.colour === "speed" ? "v" : "ti";
    var lo = D.ranges[key][0], hi = D.ranges[key][1];
    for (var g = 0; g < n; g++) {
      var p = [fr.x[3 * g] * S, fr.x[3 * g + 1] * S, fr.x[3 * g + 2] * S];
      var q = rot(p);
      items.push([q[2], q, (fr[key][g] * (key === "v" ? 1e-3 : 1e-3) - lo) / (hi - lo || 1)]);
    }
    items.sort(function (a, b) { return a[0] - b[0]; });
    var r = Math.max(1.5, k * D.radius);
    for (var j = 0; j < items.length; j++) {
      var s = px(items[j][1]);
      ctx.beginPath();
      ctx.arc(s[0], s[1], r, 0, 2 * Math.PI);
      ctx.fillStyle = cmap(items[j][2]);
      ctx.fill();
      ctx.strokeStyle = "rgba(0,0,0,0.5)";
      ctx.stroke();
    }
    label.textContent = "t = " + (fr ? fr.t.toFixed(3) : "-") + " s, " + n + " grains (frame " +
                        (view.frame + 1) + " of " + F.length + ")";
    document.body.setAttribute("data-frame", String(view.frame));
    document.body.setAttribute("data-grains", String(n));
    legend.textContent = (view.colour === "speed" ? "speed |v|: " : "insertion time: ") +
                         lo.toFixed(3) + " (dark) to " + hi.toFixed(3) + (view.colour === "speed" ? " m/s" : " s") + " (yellow)";
  }
  slider.addEventListener("input", function () { view.frame = parseInt(slider.value, 10); draw(); });
  colourSel.addEventListener("change", function () { view.colour = colourSel.value; draw(); });
  var drag = null;
  canvas.addEventListener("mousedown", function (e) { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", function () { drag = null; });
  window.addEventListener("mousemove", function (e) {
    if (!drag) return;
    view.yaw += 0.01 * (e.clientX - drag[0]);
    view.pitch = Math.max(-1.55, Math.min(1.55, view.pitch + 0.01 * (e.clientY - drag[1])));
    drag = [e.clientX, e.clientY];
    draw();
  });
  canvas.addEventListener("wheel", function (e) {
    e.preventDefault();
    view.zoom = Math.max(0.2, Math.min(20, view.zoom * (e.deltaY < 0 ? 1.1 : 1 / 1.1)));
    draw();
  }, {passive: false});
  var playing = null;
  document.getElementById("play").addEventListener("click", function () {
    if (playing) { clearInterval(playing); playing = null; return; }
    playing = setInterval(function () {
      view.frame = (view.frame + 1) % Math.max(1, F.length);
      slider.value = String(view.frame);
      draw();
    }, 120);
  });
  var m = /frame=(\w+)/.exec(window.location.hash);
  if (m) view.frame = m[1] === "last" ? F.length - 1 : Math.max(0, Math.min(F.length - 1, parseInt(m[1], 10) || 0));
  slider.value = String(view.frame);
  draw();

  // ---- time series ---------------------------------------------------------------------
  var tc = document.getElementById("series");
  var tctx = tc.getContext("2d");
  var ysel = document.getElementById("series-y");
  var readout = document.getElementById("series-readout");
  var cols = Object.keys(D.series).filter(function (c) { return c !== "time"; });
  cols.forEach(function (c) {
    var o = document.createElement("option");
    o.value = c; o.textContent = c + (D.units[c] ? " (" + D.units[c] + ")" : "");
    ysel.appendChild(o);
  });
  ysel.value = cols.indexOf("grains") >= 0 ? "grains" : cols[0];
  function finite(v) { return v !== null && isFinite(v); }
  function nice(lo, hi, n) {
    var span = hi - lo || Math.abs(hi) || 1, step = Math.pow(10, Math.floor(Math.log10(span / n)));
    [1, 2, 5, 10].some(function (f) { if (span / (step * f) <= n) { step *= f; return true; } return false; });
    var out = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + 1e-12 * span; v += step) out.push(v);
    return out;
  }
  var plotBox = null;
  function drawSeries() {
    var w = tc.width, h = tc.height, L = 70, R = 15, T = 15, B = 40;
    var t = D.series.time, y = D.series[ysel.value];
    var ys = y.filter(finite);
    var ylo = ys.length ? Math.min.apply(null, ys) : 0, yhi = ys.length ? Math.max.apply(null, ys) : 1;
    if (ylo === yhi) { ylo -= 0.5 * Math.abs(ylo) + 0.5; yhi += 0.5 * Math.abs(yhi) + 0.5; }
    var tlo = t[0], thi = t[t.length - 1] > t[0] ? t[t.length - 1] : t[0] + 1;
    plotBox = {L: L, R: w - R, T: T, B: h - B, tlo: tlo, thi: thi, ylo: ylo, yhi: yhi};
    function X(v) { return L + (v - tlo) / (thi - tlo) * (w - L - R); }
    function Y(v) { return h - B - (v - ylo) / (yhi - ylo) * (h - T - B); }
    tctx.fillStyle = "#fff"; tctx.fillRect(0, 0, w, h);
    tctx.strokeStyle = "#ccc"; tctx.fillStyle = "#333"; tctx.font = "12px sans-serif";
    nice(ylo, yhi, 6).forEach(function (v) {
      tctx.beginPath(); tctx.moveTo(L, Y(v)); tctx.lineTo(w - R, Y(v)); tctx.stroke();
      tctx.fillText(Number(v.toPrecision(4)).toString(), 4, Y(v) + 4);
    });
    nice(tlo, thi, 10).forEach(function (v) {
      tctx.beginPath(); tctx.moveTo(X(v), T); tctx.lineTo(X(v), h - B); tctx.stroke();
      tctx.fillText(Number(v.toPrecision(4)).toString(), X(v) - 8, h - B + 16);
    });
    tctx.fillText("t (s)", w / 2, h - 6);
    tctx.strokeStyle = "#1f77b4"; tctx.lineWidth = 1.5; tctx.beginPath();
    var pen = false;
    for (var i = 0; i < t.length; i++) {
      if (!finite(y[i])) { pen = false; continue; }
      if (!pen) tctx.moveTo(X(t[i]), Y(y[i])); else tctx.lineTo(X(t[i]), Y(y[i]));
      pen = true;
    }
    tctx.stroke(); tctx.lineWidth = 1;
    // the time of the 3-D view's frame
    var fr = F[view.frame];
    if (fr) { tctx.strokeStyle = "#d62728"; tctx.beginPath(); tctx.moveTo(X(fr.t), T); tctx.lineTo(X(fr.t), h - B); tctx.stroke(); }
  }
  ysel.addEventListener("change", drawSeries);
  slider.addEventListener("input", drawSeries);
  tc.addEventListener("mousemove", function (e) {
    if (!plotBox) return;
    var r = tc.getBoundingClientRect(), xs = (e.clientX - r.left) * tc.width / r.width;
    var tv = plotBox.tlo + (xs - plotBox.L) / (plotBox.R - plotBox.L) * (plotBox.thi - plotBox.tlo);
    var t = D.series.time, best = 0;
    for (var i = 1; i < t.length; i++) if (Math.abs(t[i] - tv) < Math.abs(t[best] - tv)) best = i;
    readout.textContent = "t = " + t[best] + " s: " + ysel.value + " = " + D.series[ysel.value][best];
  });
  drawSeries();
  document.body.setAttribute("data-status", "ok");
})();
