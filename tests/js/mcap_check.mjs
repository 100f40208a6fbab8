// An outside reader of a Taut MCAP file, for the tests: npm's @mcap/core (the indexed reader,
// through the summary, then the stream reader validating every CRC) and Foxglove's OMG IDL
// parser and CDR decoder on each channel's schema (JSON.parse for JSON channels). Prints one JSON object:
//   {"channels":{TOPIC:{"schema":NAME,"encoding":E,"schemaEncoding":SE,"messages":N,
//    "decodeFailures":N,"firstError":TEXT}},"statisticsMessages":N,"streamRecords":N}
//   node mcap_check.mjs FILE
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { readFileSync } from "fs";

const buf = readFileSync(process.argv[2]);
const readable = {
  size: async () => BigInt(buf.length),
  read: async (offset, length) =>
    new Uint8Array(buf.buffer, buf.byteOffset + Number(offset), Number(length)),
};
const reader = await McapIndexedReader.Initialize({ readable });
const channels = {};
const decoders = new Map();
for (const [id, ch] of reader.channelsById) {
  const schema = reader.schemasById.get(ch.schemaId);
  channels[ch.topic] = {
    schema: schema ? schema.name : "",
    encoding: ch.messageEncoding,
    schemaEncoding: schema ? schema.encoding : "",
    messages: 0,
    decodeFailures: 0,
    firstError: "",
  };
  if (schema && schema.encoding === "omgidl" && ch.messageEncoding === "cdr") {
    const reader = new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data)));
    decoders.set(id, (data) => reader.readMessage(data));
  } else if (schema && schema.encoding === "jsonschema" && ch.messageEncoding === "json") {
    JSON.parse(new TextDecoder().decode(schema.data));  // the schema itself is JSON
    const text = new TextDecoder();
    decoders.set(id, (data) => JSON.parse(text.decode(data)));
  } else {
    decoders.set(id, () => { throw new Error(`no decoder for ${ch.messageEncoding}/${schema ? schema.encoding : "none"}`); });
  }
}
for await (const m of reader.readMessages()) {
  const c = channels[reader.channelsById.get(m.channelId).topic];
  c.messages += 1;
  try {
    decoders.get(m.channelId)(m.data);
  } catch (e) {
    c.decodeFailures += 1;
    if (!c.firstError) c.firstError = String(e).slice(0, 200);
  }
}
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(new Uint8Array(buf));
let records = 0;
while (stream.nextRecord()) records += 1;
if (!stream.done()) throw new Error("the stream reader did not reach the end");
console.log(JSON.stringify({
  channels,
  statisticsMessages: Number(reader.statistics.messageCount),
  streamRecords: records,
}));
