#include "common/security/documents.hpp"

#include <cstdio>
#include <stdexcept>

#include "common/security/xml.hpp"

namespace taut::security::documents {
namespace {

// The OMG schemas the documents follow (DDS Security 1.1, 9.4.1.2 and 9.4.1.3).
constexpr const char* kXsi = "http://www.w3.org/2001/XMLSchema-instance";
constexpr const char* kGovernanceXsd =
    "http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd";
constexpr const char* kPermissionsXsd =
    "http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd";

xml::Element dds_root(const char* xsd) {
  xml::Element root("dds");
  root.attributes = {{"xmlns:xsi", kXsi}, {"xsi:noNamespaceSchemaLocation", xsd}};
  return root;
}

void add_domains(xml::Element& parent) {
  auto& range = parent.add("domains").add("id_range");
  range.add("min", std::to_string(kFirstDomain));
  range.add("max", std::to_string(kLastDomain));
}

void add_topics(xml::Element& rule, const char* kind, const std::vector<std::string>& topics) {
  // An empty <publish> would grant nothing and the schema wants at least one topic in
  // <topics>: a role that writes nothing has no <publish> at all.
  if (topics.empty()) return;
  auto& list = rule.add(kind).add("topics");
  for (const auto& t : topics) list.add("topic", t);
}

const xml::Element& need(const xml::Element& parent, const char* name) {
  const xml::Element* e = parent.child(name);
  if (e == nullptr) {
    throw std::runtime_error("<" + parent.name + "> has no <" + name + ">");
  }
  return *e;
}

std::vector<std::string> topics_of(const xml::Element& rule, const char* kind) {
  std::vector<std::string> out;
  for (const auto* block : rule.children_named(kind)) {
    for (const auto* list : block->children_named("topics")) {
      for (const auto* t : list->children_named("topic")) out.push_back(t->text);
    }
  }
  return out;
}

}  // namespace

std::string governance_xml() {
  xml::Element root = dds_root(kGovernanceXsd);
  auto& rule = root.add("domain_access_rules").add("domain_rule");
  add_domains(rule);
  rule.add("allow_unauthenticated_participants", "false");
  rule.add("enable_join_access_control", "true");
  rule.add("discovery_protection_kind", "ENCRYPT");
  rule.add("liveliness_protection_kind", "ENCRYPT");
  rule.add("rtps_protection_kind", "NONE");
  auto& topic = rule.add("topic_access_rules").add("topic_rule");
  topic.add("topic_expression", "*");
  topic.add("enable_discovery_protection", "true");
  topic.add("enable_liveliness_protection", "true");
  topic.add("enable_read_access_control", "true");
  topic.add("enable_write_access_control", "true");
  // Submessages (heartbeats, acknacks, gaps) travel unsigned: signing them (SIGN, a GMAC per
  // receiver) raised the reaction p99 by 1.4 ms and the system's CPU by 35 % over plain
  // (docs/results-security.md); the data itself is still encrypted and authenticated.
  topic.add("metadata_protection_kind", "NONE");
  topic.add("data_protection_kind", "ENCRYPT");
  return xml::write(root);
}

std::string permissions_xml(const Grant& grant) {
  xml::Element root = dds_root(kPermissionsXsd);
  auto& g = root.add("permissions").add("grant");
  g.attributes = {{"name", grant.name}};
  g.add("subject_name", grant.subject_name);
  auto& validity = g.add("validity");
  validity.add("not_before", iso_utc(grant.not_before));
  validity.add("not_after", iso_utc(grant.not_after));
  auto& rule = g.add("allow_rule");
  add_domains(rule);
  add_topics(rule, "publish", grant.publishes);
  add_topics(rule, "subscribe", grant.subscribes);
  g.add("default", grant.default_deny ? "DENY" : "ALLOW");
  return xml::write(root);
}

Grant read_permissions(const std::string& text) {
  const xml::Element root = xml::parse(text);
  if (root.name != "dds") throw std::runtime_error("the root element is not <dds>");
  const auto grants = need(root, "permissions").children_named("grant");
  if (grants.size() != 1) {
    throw std::runtime_error("expected one <grant>, found " + std::to_string(grants.size()));
  }
  const xml::Element& g = *grants.front();
  Grant out;
  for (const auto& [key, value] : g.attributes) {
    if (key == "name") out.name = value;
  }
  out.subject_name = need(g, "subject_name").text;
  const auto& validity = need(g, "validity");
  if (!parse_iso_utc(need(validity, "not_before").text, out.not_before) ||
      !parse_iso_utc(need(validity, "not_after").text, out.not_after)) {
    throw std::runtime_error("<validity> is not YYYY-MM-DDTHH:MM:SS");
  }
  for (const auto* rule : g.children_named("allow_rule")) {
    for (auto& t : topics_of(*rule, "publish")) out.publishes.push_back(std::move(t));
    for (auto& t : topics_of(*rule, "subscribe")) out.subscribes.push_back(std::move(t));
  }
  if (!g.children_named("deny_rule").empty()) {
    throw std::runtime_error("a <deny_rule> (Taut's grants have none)");
  }
  const std::string dflt = need(g, "default").text;
  if (dflt != "DENY" && dflt != "ALLOW") {
    throw std::runtime_error("<default> is '" + dflt + "', expected DENY or ALLOW");
  }
  out.default_deny = dflt == "DENY";
  return out;
}

void read_governance(const std::string& text) {
  const xml::Element root = xml::parse(text);
  if (root.name != "dds") throw std::runtime_error("the root element is not <dds>");
  if (need(root, "domain_access_rules").children_named("domain_rule").empty()) {
    throw std::runtime_error("<domain_access_rules> has no <domain_rule>");
  }
}

std::string iso_utc(std::time_t t) {
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

bool parse_iso_utc(const std::string& text, std::time_t& t) {
  std::tm tm{};
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &tm.tm_year, &tm.tm_mon, &tm.tm_mday,
                  &tm.tm_hour, &tm.tm_min, &tm.tm_sec, &consumed) != 6 ||
      static_cast<std::size_t>(consumed) != text.size()) {
    return false;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  t = timegm(&tm);
  return true;
}

}  // namespace taut::security::documents
