// The Taut live map: a Foxglove WebSocket client (subprotocol foxglove.websocket.v1) of the
// bridge that serves this page. It subscribes to the scene channels (foxglove.SceneUpdate in
// JSON, frame "map": x east, y north), /tf and /health, and draws them on a canvas.
"use strict";

const SCENE_ORDER = ["/scene/known_area", "/scene/c_obstacles", "/scene/obstacles",
  "/scene/sonar_fan", "/scene/track", "/scene/path", "/scene/goal", "/scene/current",
  "/scene/vehicle"];
const FILLS = { "/scene/known_area": "rgba(89,153,230,0.10)", "/scene/c_obstacles": "rgba(230,26,26,0.10)",
  "/scene/sonar_fan": "rgba(242,204,26,0.22)" };
// Drawn as one filled area, without outlines: its tiles touch, and outlines would draw seams.
const AREAS = new Set(["/scene/known_area"]);
const STALE_S = 3;  // a component whose newest Health is older than this is greyed

const canvas = document.getElementById("canvas");
const ctx = canvas.getContext("2d");
const view = { cx: 0, cy: 0, scale: 2, fitted: false };  // world centre [m], pixels per metre
const layers = {};     // topic -> entities of its newest SceneUpdate
let vehicle = null;    // {x, y, yaw} from /tf
let messages = 0;
let mission = null;    // the newest /status (taut.MissionStatus)
let liveTrack = [];    // /tf positions since the newest /scene/track: the track up to now
let healthAt = 0;      // performance.now() when the newest /health came
let scheduled = false;  // a frame is requested
let frames = 0;

function colorCss(c, alphaScale = 1) {
  const k = (v) => Math.round(255 * v);
  return `rgba(${k(c.r)},${k(c.g)},${k(c.b)},${c.a * alphaScale})`;
}
function toScreen(x, y) {
  return [canvas.width / 2 + (x - view.cx) * view.scale, canvas.height / 2 - (y - view.cy) * view.scale];
}
function toWorld(px, py) {
  return [view.cx + (px - canvas.width / 2) / view.scale, view.cy - (py - canvas.height / 2) / view.scale];
}
function yawOf(q) { return 2 * Math.atan2(q.z, q.w); }
// From 1 px per km to 1,000 px per metre: the grid stays finite and the view recoverable.
function clampScale(s) { return Math.min(1000, Math.max(0.001, s)); }

function drawArea(topic, entities) {
  ctx.beginPath();
  for (const e of entities) {
    for (const l of e.lines) {
      l.points.forEach((p, i) => {
        const [sx, sy] = toScreen(p.x, p.y);
        if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
      });
      ctx.closePath();
    }
  }
  ctx.fillStyle = FILLS[topic];
  ctx.fill("nonzero");
}

function drawEntities(topic, entities) {
  if (AREAS.has(topic)) return drawArea(topic, entities);
  for (const e of entities) {
    for (const l of e.lines) {
      if (l.points.length < 2) continue;
      ctx.beginPath();
      l.points.forEach((p, i) => {
        const [sx, sy] = toScreen(p.x, p.y);
        if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
      });
      if (l.type === 1) {
        ctx.closePath();
        if (FILLS[topic]) { ctx.fillStyle = FILLS[topic]; ctx.fill(); }
      }
      ctx.strokeStyle = colorCss(l.color);
      ctx.lineWidth = l.thickness;
      ctx.stroke();
    }
    for (const s of e.spheres) {
      const [sx, sy] = toScreen(s.pose.position.x, s.pose.position.y);
      ctx.beginPath();
      ctx.arc(sx, sy, Math.max(3, s.size.x / 2 * view.scale), 0, 2 * Math.PI);
      ctx.strokeStyle = colorCss(s.color);
      ctx.lineWidth = 2;
      ctx.stroke();
      ctx.fillStyle = colorCss(s.color, 0.2);
      ctx.fill();
    }
    for (const a of e.arrows) {
      const yaw = yawOf(a.pose.orientation);
      const len = (a.shaft_length + a.head_length) * view.scale;
      const [sx, sy] = toScreen(a.pose.position.x, a.pose.position.y);
      const ex = sx + len * Math.cos(yaw), ey = sy - len * Math.sin(yaw);
      ctx.strokeStyle = colorCss(a.color);
      ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(sx, sy); ctx.lineTo(ex, ey);
      const h = Math.max(6, a.head_length * view.scale);
      for (const side of [-1, 1]) {
        ctx.moveTo(ex, ey);
        ctx.lineTo(ex - h * Math.cos(yaw + side * 0.45), ey + h * Math.sin(yaw + side * 0.45));
      }
      ctx.stroke();
    }
    for (const t of e.texts) {
      const [sx, sy] = toScreen(t.pose.position.x, t.pose.position.y);
      ctx.fillStyle = colorCss(t.color);
      ctx.font = "12px system-ui, sans-serif";
      ctx.fillText(t.text, sx + 6, sy - 6);
    }
  }
}

function gridStep() {
  const target = 80 / view.scale;  // about 80 px between lines
  const p = Math.pow(10, Math.floor(Math.log10(target)));
  return [1, 2, 5, 10].map((k) => k * p).find((s) => s >= target);
}

function draw() {
  scheduled = false;
  ++frames;
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
  if (document.getElementById("follow").checked && vehicle) { view.cx = vehicle.x; view.cy = vehicle.y; }
  ctx.clearRect(0, 0, w, h);
  const step = gridStep();
  document.getElementById("grid").textContent = step;
  const [x0, y1] = toWorld(0, 0), [x1, y0] = toWorld(w, h);
  ctx.strokeStyle = "#e1e6ec";
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
    const [sx] = toScreen(x, 0); ctx.moveTo(sx, 0); ctx.lineTo(sx, h);
  }
  for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
    const [, sy] = toScreen(0, y); ctx.moveTo(0, sy); ctx.lineTo(w, sy);
  }
  ctx.stroke();
  for (const topic of SCENE_ORDER) {
    if (layers[topic]) drawEntities(topic, layers[topic]);
    if (topic === "/scene/track") drawLiveTrack();
  }
  if (vehicle) {  // a glyph of fixed size pointing along the heading, seen at any zoom
    const [sx, sy] = toScreen(vehicle.x, vehicle.y);
    const c = Math.cos(vehicle.yaw), s = -Math.sin(vehicle.yaw);  // screen y is down
    const at = (f, l) => [sx + f * c - l * s, sy + f * s + l * c];
    ctx.beginPath();
    ctx.moveTo(...at(12, 0)); ctx.lineTo(...at(-7, 6)); ctx.lineTo(...at(-4, 0)); ctx.lineTo(...at(-7, -6));
    ctx.closePath();
    ctx.fillStyle = "#111";
    ctx.fill();
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 1;
    ctx.stroke();
  }
}

// The track's newest points come once a second; /tf (10 Hz) carries it on to the vehicle.
function drawLiveTrack() {
  const lines = ((layers["/scene/track"] || [])[0] || {}).lines || [];
  const last = lines.length ? lines[0].points[lines[0].points.length - 1] : null;
  const pts = (last ? [last] : []).concat(liveTrack);
  if (pts.length < 2) return;
  ctx.beginPath();
  pts.forEach((p, i) => {
    const [sx, sy] = toScreen(p.x, p.y);
    if (i === 0) ctx.moveTo(sx, sy); else ctx.lineTo(sx, sy);
  });
  ctx.strokeStyle = "rgba(51,51,179,1)";
  ctx.lineWidth = 1.5;
  ctx.stroke();
}

const fmt = (v, digits, unit) => (v === null || v === undefined ? "-" : v.toFixed(digits) + unit);
function clock(s) {
  if (s === null || s === undefined) return "-";
  const m = Math.floor(s / 60);
  return `${m}:${String(Math.floor(s - 60 * m)).padStart(2, "0")}`;
}

// The status strip from taut.MissionStatus.
function showStatus(m) {
  mission = m;
  const set = (id, text) => { document.getElementById(id).textContent = text; };
  set("s-time", m.mission_s !== null ? `${clock(m.mission_s)} since the goal` : fmt(m.sim_s, 1, " s"));
  set("s-warp", fmt(m.warp, 1, "x"));
  set("s-sog", fmt(m.sog_mps, 2, " m/s"));
  set("s-stw", fmt(m.stw_mps, 2, " m/s"));
  set("s-heading", fmt(m.heading_deg, 0, "\u00b0"));
  set("s-dist", fmt(m.goal_distance_m, 0, " m"));
  set("s-eta", m.eta_s === null ? "-" : clock(m.eta_s));
  set("s-planner", m.planner_status.replace("PATH_", "") + (m.planner_reason ? ": " + m.planner_reason : ""));
  const outcome = document.getElementById("s-outcome");
  const ended = m.outcome === "goal reached" || m.outcome === "collision";
  outcome.textContent = ended ? `mission ended: ${m.outcome} at ${clock(m.outcome_s)}` : m.outcome;
  outcome.className = m.outcome === "collision" ? "collision" : ended ? "ended" : "";
}

// Greys the rows of components whose Health is older than STALE_S, counting the time since it came.
function markStale() {
  const since = healthAt ? (performance.now() - healthAt) / 1000 : 0;
  for (const tr of document.querySelectorAll("#health tbody tr")) {
    const age = Number(tr.dataset.age) + since;
    tr.classList.toggle("stale", age > STALE_S);
    tr.lastChild.textContent = age.toFixed(1);
  }
}
setInterval(markStale, 1000);
function redraw() {
  if (!scheduled) { scheduled = true; requestAnimationFrame(draw); }
}

// Fits the goal and the vehicle (and what is known) in the view, once data is there.
function fit() {
  const pts = [];
  for (const topic of ["/scene/goal", "/scene/vehicle", "/scene/known_area"]) {
    for (const e of layers[topic] || []) {
      for (const l of e.lines) for (const p of l.points) pts.push([p.x, p.y]);
      for (const s of e.spheres) pts.push([s.pose.position.x, s.pose.position.y]);
    }
  }
  const side = Math.min(canvas.clientWidth, canvas.clientHeight);
  if (pts.length === 0 || side <= 0) return false;
  let minx = Infinity, maxx = -Infinity, miny = Infinity, maxy = -Infinity;
  for (const [x, y] of pts) {  // a loop: spreading a long known area into Math.min overflows
    minx = Math.min(minx, x); maxx = Math.max(maxx, x); miny = Math.min(miny, y); maxy = Math.max(maxy, y);
  }
  view.cx = (minx + maxx) / 2; view.cy = (miny + maxy) / 2;
  const span = Math.max(maxx - minx, maxy - miny, 50) * 1.25;
  view.scale = clampScale(side / span);
  redraw();
  return true;
}

function showHealth(table) {
  const body = document.querySelector("#health tbody");
  body.replaceChildren(...table.components.map((c) => {
    const tr = document.createElement("tr");
    tr.dataset.component = c.component;
    tr.dataset.age = c.age_s;
    const state = c.state.replace("STATE_", "");
    const cells = [[c.component.replace(/^taut-/, "") + (c.host ? "@" + c.host : ""), ""], [state, state],
      [c.mode, ""], [c.cycle_p99_ms.toFixed(2), "n"], [String(c.deadline_misses), "n"], [c.age_s.toFixed(1), "n"]];
    for (const [text, cls] of cells) {
      const td = document.createElement("td");
      td.textContent = text;
      if (cls) td.className = cls;
      tr.appendChild(td);
    }
    tr.firstChild.title = cells[0][0];  // the whole name and host, when it is cut
    return tr;
  }));
}

function connect() {
  const status = document.getElementById("status");
  // Over TLS when the page came over it; the token (beyond loopback) as the page was given it.
  const scheme = location.protocol === "https:" ? "wss" : "ws";
  const ws = new WebSocket(`${scheme}://${location.host}/${location.search}`,
                           ["foxglove.websocket.v1"]);
  ws.binaryType = "arraybuffer";
  const topics = {};  // subscription id -> topic
  const decoder = new TextDecoder();
  let opened = false;
  ws.onopen = () => { opened = true; status.textContent = "connected"; status.className = ""; };
  ws.onclose = (ev) => {
    // 1013 (try again later): the bridge serves as many viewers as it may. 1001: it stopped.
    const ended = mission && (mission.outcome === "goal reached" || mission.outcome === "collision");
    if (!opened && status.textContent !== "connecting") {  // a retry that failed: the last word stays
      setTimeout(connect, 2000);
      return;
    }
    if (ev.code === 1013) {
      status.textContent = `${ev.reason || "server full"}: retrying`;
    } else if (ended) {
      status.textContent = `mission ended: ${mission.outcome}; ${ev.reason || "disconnected"}`;
    } else {
      status.textContent = (ev.code === 1001 && ev.reason ? ev.reason : "disconnected") + ": retrying";
    }
    status.className = ended ? "" : "down";
    markStale();
    setTimeout(connect, ev.code === 1013 ? 5000 : 1000);
  };
  ws.onmessage = (ev) => {
    if (typeof ev.data === "string") {
      const m = JSON.parse(ev.data);
      if (m.op === "advertise") {
        const subs = [];
        for (const c of m.channels) {
          if (c.encoding !== "json") continue;
          const id = subs.length + 1;
          topics[id] = c.topic;
          subs.push({ id, channelId: c.id });
        }
        ws.send(JSON.stringify({ op: "subscribe", subscriptions: subs }));
      } else if (m.op === "status" && m.level >= 2) {
        status.textContent = "bridge: " + m.message;
      }
      return;
    }
    const data = new DataView(ev.data);
    if (data.getUint8(0) !== 1) return;
    const topic = topics[data.getUint32(1, true)];
    const msg = JSON.parse(decoder.decode(new Uint8Array(ev.data, 13)));
    ++messages;
    if (topic === "/tf") {
      vehicle = { x: msg.translation.x, y: msg.translation.y, yaw: yawOf(msg.rotation) };
      // A point each 0.5 m, as the track itself (a vehicle holding still adds none), at most 2000.
      const lastLive = liveTrack[liveTrack.length - 1];
      if (!lastLive || Math.hypot(vehicle.x - lastLive.x, vehicle.y - lastLive.y) >= 0.5) {
        liveTrack.push({ x: vehicle.x, y: vehicle.y });
        if (liveTrack.length > 2000) liveTrack.splice(0, liveTrack.length - 2000);
      }
      document.getElementById("vehicle-pos").textContent =
        `vehicle: N ${vehicle.y.toFixed(1)} m, E ${vehicle.x.toFixed(1)} m`;
    } else if (topic === "/health") {
      healthAt = performance.now();
      showHealth(msg);
      markStale();
    } else if (topic === "/status") {
      showStatus(msg);
    } else if (topic && topic.startsWith("/scene/")) {
      layers[topic] = msg.entities;
      if (topic === "/scene/track") liveTrack = [];
      if (!view.fitted && layers["/scene/goal"] && layers["/scene/vehicle"]) view.fitted = fit();
    }
    status.textContent = `connected: ${messages} messages`;
    redraw();
  };
}

// Pan by dragging, zoom with the wheel about the pointer.
let drag = null;
canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
window.addEventListener("mouseup", () => { drag = null; });
window.addEventListener("mousemove", (e) => {
  if (!drag) return;
  view.cx -= (e.clientX - drag[0]) / view.scale;
  view.cy += (e.clientY - drag[1]) / view.scale;
  drag = [e.clientX, e.clientY];
  redraw();
});
canvas.addEventListener("wheel", (e) => {
  e.preventDefault();
  const r = canvas.getBoundingClientRect();
  const [wx, wy] = toWorld(e.clientX - r.left, e.clientY - r.top);
  view.scale = clampScale(view.scale * Math.exp(-e.deltaY * 0.0015));
  const [nx, ny] = toWorld(e.clientX - r.left, e.clientY - r.top);
  view.cx += wx - nx; view.cy += wy - ny;
  redraw();
}, { passive: false });
window.addEventListener("resize", redraw);
document.getElementById("fit").addEventListener("click", fit);
document.getElementById("follow").addEventListener("change", redraw);

// For tests and the curious: where the vehicle is, in the world and on the screen.
window.tautMap = {
  vehicle: () => vehicle,
  vehicleOnScreen: () => (vehicle ? toScreen(vehicle.x, vehicle.y) : null),
  messages: () => messages,
  frames: () => frames,
  // Pixels of the map drawn in something other than the background (a coarse sample).
  inkedPixels: () => {
    const d = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4 * 7) if (d[i] > 0) ++n;
    return n;
  },
  components: () => [...document.querySelectorAll("#health tbody tr")].map((tr) => tr.dataset.component),
  staleComponents: () => [...document.querySelectorAll("#health tbody tr.stale")].map((tr) => tr.dataset.component),
  // The status strip as shown, and the connection line.
  strip: () => Object.fromEntries([...document.querySelectorAll("#strip span[id]")].map((e) => [e.id.slice(2), e.textContent])),
  status: () => document.getElementById("status").textContent,
  mission: () => mission,
};
connect();
