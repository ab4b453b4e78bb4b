// The HTML, style and script of view.html (view_page.h): the page's text before its data
// (a JSON script element) and after it. The script draws what view_page.cpp computed; it
// does no kinematics. It makes no network request and uses no external resource.
#include "fingergait/figures/view_page.h"

namespace fingergait::figures {

const char* const kViewPageHead = R"HTML(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>fingergait view: @TITLE@</title>
<style>
body{font:13px/1.35 sans-serif;margin:8px;color:#111;background:#fff}
h1{font-size:15px;margin:0 0 6px 0;font-weight:600}
#main{display:flex;gap:10px;align-items:flex-start}
#scene{border:1px solid #ccc;display:block}
#side{display:flex;flex-direction:column;gap:6px}
#readout{font:12px/1.35 monospace;margin:0;white-space:pre;min-width:330px}
#controls{margin:6px 0;display:flex;gap:8px;align-items:center}
#timeline,#plots{display:block;border:1px solid #ccc;margin-top:4px;cursor:pointer}
.hint{color:#666}
body.frame{margin:0;overflow:hidden}
body.frame>*:not(#main){display:none}
body.frame #side{display:none}
body.frame #scene{border:0}
</style></head>
<body>
<h1>@TITLE@</h1>
<div id="main"><canvas id="scene" width="640" height="480"></canvas>
<div id="side"><pre id="readout"></pre><canvas id="cspace" width="330" height="120"></canvas></div></div>
<div id="controls"><button id="play" type="button">play</button>
<label>speed <select id="speed"><option>0.1</option><option>0.25</option><option>0.5</option>
<option selected>1</option><option>2</option><option>4</option><option>10</option></select></label>
<span class="hint">space: play/pause, &larr; &rarr;: one row, click the timeline or the plots to seek</span>
<span id="link" class="hint"></span></div>
<canvas id="timeline" width="960" height="56"></canvas>
<canvas id="plots" width="960" height="240"></canvas>
<script type="application/json" id="fg-data">)HTML";

const char* const kViewPageTail = R"HTML(</script>
<script>
"use strict";
(function () {
  const D = JSON.parse(document.getElementById("fg-data").textContent);
  const N = D.t.length, C = D.colors, nf = D.fingers.length;
  const drawIdx = D.draw.map(function (d) { return d[0]; });
  const kindColor = { roll: C.fingerActive, gait: C.fingerIdle, slide: C.fingerSliding };
  const t0 = D.t[0], t1 = D.t[N - 1], span = Math.max(t1 - t0, 1e-12);
  let cur = 0, playing = false, simT = t0, last = null, frameMode = false;

  // The last row at or before time T (the first row before it).
  function rowAt(T) {
    if (!(T >= D.t[0])) return 0;
    let lo = 0, hi = N - 1;
    const tol = 1e-9 * Math.max(1, Math.abs(T));
    while (lo < hi) {
      const m = (lo + hi + 1) >> 1;
      if (D.t[m] <= T + tol) lo = m; else hi = m - 1;
    }
    return lo;
  }
  // The drawn row shown for row r: the last drawn at or before it.
  function drawnFor(r) {
    let lo = 0, hi = drawIdx.length - 1;
    while (lo < hi) {
      const m = (lo + hi + 1) >> 1;
      if (drawIdx[m] <= r) lo = m; else hi = m - 1;
    }
    return D.draw[lo];
  }
  function fmt(v, d) { return v === null || v === undefined ? "-" : Number(v).toFixed(d); }
  function sig(v) { return v === null || v === undefined ? "-" : Number(v).toPrecision(4); }

  // The renderer's pixel map (render/scene.h): uniform scale, the view's centre at the centre.
  function pixelMap(W, H) {
    const v = D.view;
    const s = Math.min(W / (v[1] - v[0]), H / (v[3] - v[2]));
    const cx = 0.5 * (v[0] + v[1]), cy = 0.5 * (v[2] + v[3]);
    return { s: s, x0: 0.5 * W - s * cx, y0: 0.5 * H + s * cy };
  }

  function drawScene(ctx, W, H, r) {
    const m = pixelMap(W, H), px = H / 720, rho = D.rho, S = D.sizes, wd = S.widths;
    const P = function (x, y) { return [m.x0 + m.s * x, m.y0 - m.s * y]; };
    const g = drawnFor(r), pose = g[1], fing = g[2], cons = g[3], arr = g[4];
    const c = Math.cos(pose[2]), sn = Math.sin(pose[2]);
    const O = function (x, y) { return P(pose[0] + c * x - sn * y, pose[1] + sn * x + c * y); };
    function poly(pts, fill, stroke, width) {
      ctx.beginPath();
      ctx.moveTo(pts[0][0], pts[0][1]);
      for (let i = 1; i < pts.length; ++i) ctx.lineTo(pts[i][0], pts[i][1]);
      ctx.closePath();
      if (fill) { ctx.fillStyle = fill; ctx.fill(); }
      if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = width; ctx.stroke(); }
    }
    function line(a, b, color, width) {
      ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]);
      ctx.strokeStyle = color; ctx.lineWidth = width; ctx.lineCap = "butt"; ctx.stroke();
    }
    function disk(p, radius, fill, stroke, width) {
      ctx.beginPath(); ctx.arc(p[0], p[1], radius * m.s, 0, 2 * Math.PI);
      if (fill) { ctx.fillStyle = fill; ctx.fill(); }
      if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = width; ctx.stroke(); }
    }
    // An arrow in world units from a to b, its head kArrowHead·ρ (at most half its length).
    function arrow(a, b, color) {
      const dx = b[0] - a[0], dy = b[1] - a[1], len = Math.hypot(dx, dy);
      if (!(len > 0)) return;
      const ux = dx / len, uy = dy / len, head = Math.min(S.arrowHead * rho, 0.5 * len);
      const bx = b[0] - head * ux, by = b[1] - head * uy;
      line(P(a[0], a[1]), P(bx, by), color, wd[4] * px);
      poly([P(b[0], b[1]), P(bx - 0.5 * head * uy, by + 0.5 * head * ux),
            P(bx + 0.5 * head * uy, by - 0.5 * head * ux)], color);
    }
    ctx.fillStyle = C.background;
    ctx.fillRect(0, 0, W, H);
    // 1, 2: the object and its mark.
    const ol = [];
    for (let k = 0; k < D.outline.length; k += 2) ol.push(O(D.outline[k], D.outline[k + 1]));
    poly(ol, C.objectFill, C.objectOutline, wd[0] * px);
    const mk = D.mark, tip = mk[2], head = mk[4];
    line(O(mk[0], 0), O(tip - head, 0), C.objectMark, wd[1] * px);
    poly([O(tip, 0), O(tip - head, 0.5 * head), O(tip - head, -0.5 * head)], C.objectMark);
    disk(P(pose[0], pose[1]), S.markDot * rho, C.objectMark);
    // 3: the fingers: base plate, links, tip, joints.
    for (let i = 0; i < nf; ++i) {
      const f = D.fingers[i], o = i * 9, code = fing[o];
      const body = code === 2 ? C.fingerSliding : code === 1 ? C.fingerActive : C.fingerIdle;
      const b = [];
      for (let k = 0; k < 8; k += 2) b.push(P(f.base[k], f.base[k + 1]));
      poly(b, C.basePlate, C.fingerOutline, wd[2] * px);
      for (let j = 0; j < 3; ++j) {
        const ax = fing[o + 1 + 2 * j], ay = fing[o + 2 + 2 * j];
        const bx = fing[o + 3 + 2 * j], by = fing[o + 4 + 2 * j];
        const l = Math.hypot(bx - ax, by - ay) || 1, sx = -0.5 * f.w * (by - ay) / l,
              sy = 0.5 * f.w * (bx - ax) / l;
        poly([P(ax - sx, ay - sy), P(bx - sx, by - sy), P(bx + sx, by + sy), P(ax + sx, ay + sy)],
             body, C.fingerOutline, wd[2] * px);
      }
      disk(P(fing[o + 7], fing[o + 8]), f.r, body, C.fingerOutline, wd[2] * px);
      for (let j = 0; j < 3; ++j)
        disk(P(fing[o + 1 + 2 * j], fing[o + 2 + 2 * j]), S.joint * f.w, C.joint);
    }
    // 4, 5: the contacts, the slider's last: sector edges, points; the slider's arrows, ring.
    for (let pass = 0; pass < 2; ++pass)
      for (let k = 0; k < cons.length; k += 7) {
        if (cons[k] !== pass) continue;
        const p = P(cons[k + 1], cons[k + 2]), color = pass ? C.fingerSliding : C.contact;
        line(p, P(cons[k + 3], cons[k + 4]), color, wd[3] * px);
        line(p, P(cons[k + 5], cons[k + 6]), color, wd[3] * px);
        if (!pass) { disk(p, S.contact * rho, C.contact); continue; }
        for (let a = 0; a < arr.length; a += 5)
          if (arr[a] < 2)
            arrow([arr[a + 1], arr[a + 2]], [arr[a + 3], arr[a + 4]], arr[a] ? C.friction : C.slip);
        disk(p, S.contact * rho, C.background, C.fingerSliding, wd[5] * px);
      }
    // 6: a load's contact forces.
    for (let a = 0; a < arr.length; a += 5)
      if (arr[a] === 2) arrow([arr[a + 1], arr[a + 2]], [arr[a + 3], arr[a + 4]], C.loadForce);
    // 7: the label.
    ctx.fillStyle = C.text;
    ctx.font = Math.round(20 * px) + "px sans-serif";
    const ph = D.phases[phaseOf(r)];
    ctx.fillText("row " + r + "  t = " + fmt(D.t[r], 3) + "  phase " + D.phase[r] + " (" +
                 ph.kind + ")  " + (ph.kind === "slide" ? "finger " + (ph.finger + 1) + " slides  " : "") +
                 (D.fc[r] ? "force-closure" : "not force-closure") +
                 (D.modes[r] ? "  modes " + D.modes[r] : "") + (g[5] ? "  " + g[5] : ""),
                 12 * px, 28 * px);
  }

  // The index into D.phases of row r's phase run.
  function phaseOf(r) {
    let lo = 0, hi = D.phases.length - 1;
    while (lo < hi) {
      const m = (lo + hi + 1) >> 1;
      if (D.phases[m].rows[0] <= r) lo = m; else hi = m - 1;
    }
    return lo;
  }

  function readout(r) {
    const ph = D.phases[phaseOf(r)];
    let s = "t        " + fmt(D.t[r], 4) + "   row " + r + " of " + N + "\n";
    s += "phase    " + D.phase[r] + " " + ph.kind + (ph.finger >= 0 ? " finger " + (ph.finger + 1) : "") + "\n";
    s += "FC       " + (D.fc[r] ? "force-closure" : "not force-closure") + "\n";
    s += "modes    " + (D.modes[r] || "none") + "\n";
    s += "epsilon  " + sig(D.epsilon[r]) + "\n";
    s += "clear.   " + sig(D.clearance[r]) + "\n";
    if (D.grip) s += "grip     " + sig(D.grip[r]) + "\n";
    for (let i = 0; i < nf; ++i) {
      const q = D.q[r], u = D.u[r][i];
      s += "finger " + (i + 1) + " q " + fmt(q[3 * i], 4) + " " + fmt(q[3 * i + 1], 4) + " " +
           fmt(q[3 * i + 2], 4) + (u === null ? "  lifted" : "  u " + fmt(u, 4)) + "\n";
    }
    return s;
  }

  // Canvases at the device's pixel ratio; their drawing sizes in CSS pixels.
  function fit(canvas, w, h) {
    const dpr = window.devicePixelRatio || 1;
    canvas.style.width = w + "px"; canvas.style.height = h + "px";
    canvas.width = Math.round(w * dpr); canvas.height = Math.round(h * dpr);
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return ctx;
  }
  // A canvas's picture kept in an offscreen canvas, and drawn back.
  function snapshot(canvas) {
    const copy = document.createElement("canvas");
    copy.width = canvas.width; copy.height = canvas.height;
    copy.getContext("2d").drawImage(canvas, 0, 0);
    return copy;
  }
  function restore(ctx, copy) {
    ctx.save(); ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, copy.width, copy.height); ctx.drawImage(copy, 0, 0);
    ctx.restore();
  }
  const el = function (id) { return document.getElementById(id); };
  let sceneCtx, sceneW, sceneH, tlCtx, tlW, plCtx, plW, csCtx, plotsBg, csBg;
  const tlH = 56, plH = D.grip ? 240 : 170, csH = 110;

  function layout() {
    frameMode = /(^|&)frame(&|$)/.test(location.hash.slice(1));
    document.body.classList.toggle("frame", frameMode);
    if (frameMode) {
      sceneW = window.innerWidth; sceneH = window.innerHeight;
    } else {
      sceneW = Math.max(320, Math.min(720, window.innerWidth - 370));
      sceneH = Math.round(sceneW * 0.75);
    }
    sceneCtx = fit(el("scene"), sceneW, sceneH);
    if (frameMode) return;
    tlW = Math.max(320, window.innerWidth - 20);
    plW = tlW;
    tlCtx = fit(el("timeline"), tlW, tlH);
    plCtx = fit(el("plots"), plW, plH);
    csCtx = fit(el("cspace"), 330, csH);
    plotsBg = null; csBg = null;
  }

  const tx = function (t, W) { return 4 + (W - 8) * (t - t0) / span; };
  function drawTimeline(r) {
    const ctx = tlCtx, W = tlW;
    ctx.clearRect(0, 0, W, tlH);
    ctx.font = "11px sans-serif"; ctx.textBaseline = "middle";
    for (const ph of D.phases) {
      const a = tx(D.t[ph.rows[0]], W), b = Math.max(tx(D.t[ph.rows[1]], W), a + 1);
      ctx.fillStyle = kindColor[ph.kind] || C.fingerIdle;
      ctx.fillRect(a, 4, b - a, 22);
      ctx.strokeStyle = "#fff"; ctx.lineWidth = 1; ctx.strokeRect(a, 4, b - a, 22);
      const label = ph.kind + (ph.finger >= 0 ? " " + (ph.finger + 1) : "");
      if (ctx.measureText(label).width + 4 < b - a) {
        ctx.fillStyle = "#000"; ctx.fillText(label, a + 2, 15);
      }
    }
    for (const st of D.stages) {
      const first = D.phases.find(function (p) { return p.index === st.phases[0]; });
      const lastp = D.phases.filter(function (p) { return p.index === st.phases[1]; }).pop();
      if (!first || !lastp) continue;
      const a = tx(D.t[first.rows[0]], W), b = Math.max(tx(D.t[lastp.rows[1]], W), a + 1);
      ctx.fillStyle = st.kind === "roll" ? "#f6d9b8" : "#dcdcdf";
      ctx.fillRect(a, 30, b - a, 22);
      ctx.strokeStyle = "#fff"; ctx.strokeRect(a, 30, b - a, 22);
      let label = st.kind + (st.words ? ": " + st.words : "");
      while (label.length > 1 && ctx.measureText(label).width + 4 > b - a) label = label.slice(0, -1);
      if (ctx.measureText(label).width + 4 <= b - a) { ctx.fillStyle = "#000"; ctx.fillText(label, a + 2, 41); }
    }
    const x = tx(D.t[r], W);
    ctx.fillStyle = "#000"; ctx.fillRect(x - 1, 0, 2, tlH);
  }

  // The plots under the timeline: ε, the clearance, the grip force; drawn once, the cursor
  // on top.
  function plotSeries() {
    const s = [{ name: "epsilon", v: D.epsilon }, { name: "clearance", v: D.clearance }];
    if (D.grip) s.push({ name: "grip force", v: D.grip });
    return s;
  }
  function drawPlots(r) {
    const ctx = plCtx, W = plW, series = plotSeries(), h = plH / series.length;
    if (!plotsBg) {
      ctx.clearRect(0, 0, W, plH);
      ctx.font = "11px sans-serif"; ctx.textBaseline = "top";
      series.forEach(function (sr, k) {
        let lo = Infinity, hi = -Infinity;
        for (const v of sr.v) if (v !== null && isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
        if (!(hi >= lo)) { lo = 0; hi = 1; }
        if (hi === lo) { hi += 0.5; lo -= 0.5; }
        const y = function (v) { return k * h + h - 4 - (h - 20) * (v - lo) / (hi - lo); };
        ctx.strokeStyle = "#ddd"; ctx.beginPath(); ctx.moveTo(0, k * h + h - 0.5); ctx.lineTo(W, k * h + h - 0.5); ctx.stroke();
        ctx.strokeStyle = k === 0 ? C.contact : k === 1 ? C.objectOutline : C.loadForce;
        ctx.lineWidth = 1.2; ctx.beginPath();
        let pen = false;
        for (let i = 0; i < N; ++i) {
          const v = sr.v[i];
          if (v === null || !isFinite(v)) { pen = false; continue; }
          const X = tx(D.t[i], W), Y = y(v);
          if (pen) ctx.lineTo(X, Y); else ctx.moveTo(X, Y);
          pen = true;
        }
        ctx.stroke();
        ctx.fillStyle = "#000";
        ctx.fillText(sr.name + "  [" + lo.toPrecision(3) + ", " + hi.toPrecision(3) + "]", 6, k * h + 3);
      });
      plotsBg = snapshot(ctx.canvas);
    } else {
      restore(ctx, plotsBg);
    }
    const x = tx(D.t[r], W);
    ctx.fillStyle = "#000"; ctx.fillRect(x - 0.5, 0, 1, plH);
    ctx.font = "11px sans-serif"; ctx.textBaseline = "top";
    series.forEach(function (sr, k) {
      const v = sr.v[r], text = sig(v);
      ctx.fillStyle = "#000";
      ctx.fillText(text, Math.min(x + 4, W - 60), k * h + 16);
    });
  }

  // The contacts' path in C3 as three u-panels, (u1, u2), (u2, u3), (u1, u3), points where
  // both contacts touch, the current point marked. Each axis spans its u's range over the run
  // (padded), or [0, 2π) with u wrapped when that range is wider than 2π.
  const pairs = nf >= 3 ? [[0, 1], [1, 2], [0, 2]] : nf === 2 ? [[0, 1]] : [];
  const uRange = [];
  for (let i = 0; i < nf; ++i) {
    let lo = Infinity, hi = -Infinity;
    for (let r = 0; r < N; ++r) {
      const u = D.u[r][i];
      if (u !== null) { lo = Math.min(lo, u); hi = Math.max(hi, u); }
    }
    if (!(hi >= lo)) { lo = 0; hi = 2 * Math.PI; }
    const pad = Math.max(0.05 * (hi - lo), 0.05);
    uRange.push(hi - lo > 2 * Math.PI ? { wrap: true, lo: 0, hi: 2 * Math.PI }
                                      : { wrap: false, lo: lo - pad, hi: hi + pad });
  }
  const axis = function (i, u) {
    const g = uRange[i], p = 2 * Math.PI;
    const v = g.wrap ? ((u % p) + p) % p : u;
    return (v - g.lo) / (g.hi - g.lo);
  };
  function drawCspace(r) {
    const ctx = csCtx, side = csH - 14;
    const at = function (k, a, b) {
      const x0 = k * (side + 10) + 4, pr = pairs[k];
      return [x0 + side * axis(pr[0], a), 2 + side - side * axis(pr[1], b)];
    };
    if (!csBg) {
      ctx.clearRect(0, 0, 330, csH);
      ctx.font = "10px sans-serif"; ctx.textBaseline = "top";
      pairs.forEach(function (pr, k) {
        const x0 = k * (side + 10) + 4;
        ctx.strokeStyle = "#999"; ctx.lineWidth = 1; ctx.strokeRect(x0 + 0.5, 2.5, side, side);
        ctx.fillStyle = "#000";
        ctx.fillText("u" + (pr[0] + 1) + " \u2192, u" + (pr[1] + 1) + " \u2191", x0, side + 3);
        let prev = null;
        ctx.lineWidth = 1.5;
        for (let i = 0; i < N; ++i) {
          const a = D.u[i][pr[0]], b = D.u[i][pr[1]];
          if (a === null || b === null) { prev = null; continue; }
          const p = at(k, a, b), color = kindColor[D.phases[phaseOf(i)].kind] || "#888";
          if (prev && D.phase[i] === D.phase[i - 1] && Math.hypot(p[0] - prev[0], p[1] - prev[1]) < 0.5 * side) {
            ctx.strokeStyle = color; ctx.beginPath(); ctx.moveTo(prev[0], prev[1]); ctx.lineTo(p[0], p[1]); ctx.stroke();
          } else {
            ctx.fillStyle = color; ctx.fillRect(p[0] - 1, p[1] - 1, 2, 2);
          }
          prev = p;
        }
      });
      csBg = snapshot(ctx.canvas);
    } else {
      restore(ctx, csBg);
    }
    pairs.forEach(function (pr, k) {
      const a = D.u[r][pr[0]], b = D.u[r][pr[1]];
      if (a === null || b === null) return;
      const p = at(k, a, b);
      ctx.beginPath(); ctx.arc(p[0], p[1], 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = C.contact; ctx.fill(); ctx.strokeStyle = "#000"; ctx.stroke();
    });
  }

  function show(r) {
    cur = Math.max(0, Math.min(N - 1, r));
    drawScene(sceneCtx, sceneW, sceneH, cur);
    if (frameMode) return;
    el("readout").textContent = readout(cur);
    drawTimeline(cur);
    drawPlots(cur);
    drawCspace(cur);
    el("link").textContent = "#t=" + D.t[cur] + "  #row=" + cur;
  }

  function fromHash() {
    const parts = location.hash.slice(1).split("&");
    let r = null;
    for (const p of parts) {
      if (p.indexOf("t=") === 0) { const T = parseFloat(p.slice(2)); if (isFinite(T)) r = rowAt(T); }
      if (p.indexOf("row=") === 0) { const k = parseInt(p.slice(4), 10); if (isFinite(k)) r = k; }
    }
    return r;
  }

  function setPlaying(on) {
    playing = on && N > 1;
    el("play").textContent = playing ? "pause" : "play";
    if (playing) {
      if (cur >= N - 1) cur = 0;
      simT = D.t[cur]; last = null;
      window.setTimeout(tick, 0);
    }
  }
  // Playback on a timer (about 30 frames a second), the run's time advancing with the wall
  // clock times the speed.
  function tick() {
    if (!playing) return;
    const now = performance.now();
    if (last !== null) simT += (now - last) / 1000 * parseFloat(el("speed").value);
    last = now;
    if (simT >= t1) { show(N - 1); setPlaying(false); return; }
    show(Math.max(cur, rowAt(simT)));
    window.setTimeout(tick, 33);
  }
  function seek(ev, canvas, W) {
    const rect = canvas.getBoundingClientRect();
    const T = t0 + (ev.clientX - rect.left - 4) / (W - 8) * span;
    setPlaying(false);
    show(rowAt(T));
  }

  layout();
  const h = fromHash();
  show(h === null ? 0 : h);
  el("play").addEventListener("click", function () { setPlaying(!playing); });
  el("timeline").addEventListener("click", function (ev) { seek(ev, el("timeline"), tlW); });
  el("plots").addEventListener("click", function (ev) { seek(ev, el("plots"), plW); });
  window.addEventListener("hashchange", function () {
    layout();
    const k = fromHash();
    setPlaying(false);
    show(k === null ? cur : k);
  });
  window.addEventListener("resize", function () { layout(); show(cur); });
  document.addEventListener("keydown", function (ev) {
    if (ev.key === "ArrowRight" || ev.key === "ArrowLeft") {
      setPlaying(false);
      show(cur + (ev.key === "ArrowRight" ? 1 : -1));
      ev.preventDefault();
    } else if (ev.key === " ") {
      setPlaying(!playing);
      ev.preventDefault();
    }
  });
})();
</script>
</body></html>
)HTML";

}  // namespace fingergait::figures
