// An outside reader of a Taut MCAP file, for the tests: npm's @mcap/core (the indexed reader,
// through the summary, then the stream reader validating every CRC) and Foxglove's OMG IDL
// parser and CDR decoder on each channel's schema. Prints one JSON object:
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
  if (schema) {
    decoders.set(id, new MessageReader(schema.name, parseIDL(new TextDecoder().decode(schema.data))));
  }
}
for await (const m of reader.readMessages()) {
  const c = channels[reader.channelsById.get(m.channelId).topic];
  c.messages += 1;
  try {
    decoders.get(m.channelId).readMessage(m.data);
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
