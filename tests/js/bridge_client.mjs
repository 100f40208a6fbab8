// An outside client of `taut bridge`, for the tests: Foxglove's own WebSocket client
// (@foxglove/ws-protocol) over npm's `ws`. It waits for the advertisement, subscribes to every
// channel and decodes each message by its channel's schema (OMG IDL CDR with Foxglove's
// decoder, or JSON). Prints one JSON object:
//   {"serverInfo":{...},"channels":{TOPIC:{"id":N,"encoding":E,"schemaName":S,
//    "schemaEncoding":SE,"messages":N,"decodeFailures":N,"firstError":T,"firstS":T,"lastS":T,
//    "last":MESSAGE (JSON channels, messages under 2 kB)}},
//    "statuses":[...]}
//   node bridge_client.mjs URL SECONDS            every channel, read as fast as they come
//   node bridge_client.mjs URL SECONDS --stall    subscribe, then stop reading the socket
//                                                 (a slow client) until SECONDS have passed
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;
const [url, secondsText, mode] = process.argv.slice(2);
const seconds = Number(secondsText);
const stall = mode === "--stall";
const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const out = { serverInfo: null, channels: {}, statuses: [] };
const bySub = new Map();
const t0 = Date.now();

client.on("serverInfo", (info) => { out.serverInfo = info; });
client.on("status", (s) => { out.statuses.push(s); });
client.on("error", (e) => { out.statuses.push({ level: 2, message: "client error: " + String(e) }); });
client.on("advertise", (channels) => {
  for (const ch of channels) {
    const entry = {
      id: ch.id, encoding: ch.encoding, schemaName: ch.schemaName,
      schemaEncoding: ch.schemaEncoding, schemaBytes: ch.schema.length, messages: 0,
      decodeFailures: 0, firstError: "", firstS: -1, lastS: -1,
    };
    out.channels[ch.topic] = entry;
    let decode;
    try {
      if (ch.encoding === "cdr" && ch.schemaEncoding === "omgidl") {
        const reader = new MessageReader(ch.schemaName, parseIDL(ch.schema));
        decode = (data) => reader.readMessage(data);
      } else if (ch.encoding === "json") {
        JSON.parse(ch.schema);  // the jsonschema text must itself be JSON
        const text = new TextDecoder();
        decode = (data) => JSON.parse(text.decode(data));
      } else {
        throw new Error(`no decoder for ${ch.encoding}/${ch.schemaEncoding}`);
      }
    } catch (e) {
      entry.firstError = "schema: " + String(e).slice(0, 200);
      decode = () => { throw e; };
    }
    const sub = client.subscribe(ch.id);
    bySub.set(sub, { entry, decode });
  }
  if (stall) ws._socket.pause();  // read nothing more: the server's sends back up
});
client.on("message", ({ subscriptionId, data }) => {
  const s = bySub.get(subscriptionId);
  if (!s) return;
  const t = (Date.now() - t0) / 1000;
  s.entry.messages += 1;
  if (s.entry.firstS < 0) s.entry.firstS = t;
  s.entry.lastS = t;
  try {
    const m = s.decode(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
    if (s.entry.encoding === "json" && data.byteLength < 2048) s.entry.last = m;
  } catch (e) {
    s.entry.decodeFailures += 1;
    if (!s.entry.firstError) s.entry.firstError = String(e).slice(0, 200);
  }
});
setTimeout(() => {
  console.log(JSON.stringify(out));
  process.exit(0);
}, seconds * 1000);
