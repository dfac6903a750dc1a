// Reads the permissions document with libxml2.
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <climits>
#include <memory>
#include <optional>

#include "drivers/dds/keystore/permissions_xml.hpp"
#include "time_format.hpp"

namespace ravon::drivers::dds::keystore {

namespace {

struct ParserContextDeleter {
  void operator()(xmlParserCtxt* context) const { xmlFreeParserCtxt(context); }
};
struct DocumentDeleter {
  void operator()(xmlDoc* document) const { xmlFreeDoc(document); }
};
struct XmlStringDeleter {
  void operator()(xmlChar* text) const { xmlFree(text); }
};
using ParserContextPtr = std::unique_ptr<xmlParserCtxt, ParserContextDeleter>;
using DocumentPtr = std::unique_ptr<xmlDoc, DocumentDeleter>;
using XmlStringPtr = std::unique_ptr<xmlChar, XmlStringDeleter>;

// libxml2 prints some errors (a failed encoding conversion) through its generic handler, past
// XML_PARSE_NOERROR; while a document is read here they are dropped: the parser's error is in the message.
void drop_generic_error(void*, const char*, ...) {}

class QuietGenericErrors {
 public:
  QuietGenericErrors() : previous_(xmlGenericError), previous_context_(xmlGenericErrorContext) {
    xmlSetGenericErrorFunc(nullptr, drop_generic_error);
  }
  ~QuietGenericErrors() { xmlSetGenericErrorFunc(previous_context_, previous_); }
  QuietGenericErrors(const QuietGenericErrors&) = delete;
  QuietGenericErrors& operator=(const QuietGenericErrors&) = delete;

 private:
  xmlGenericErrorFunc previous_;
  void* previous_context_;
};

std::string_view name_of(const xmlNode* node) {
  return reinterpret_cast<const char*>(node->name);
}

bool is_element(const xmlNode* node, std::string_view name) {
  return node->type == XML_ELEMENT_NODE && name_of(node) == name;
}

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  tl::unexpected<hal::Error> refuse(const xmlNode* node, std::string_view what) const {
    std::string where = source_;
    if (node) where += ": line " + std::to_string(xmlGetLineNo(node));
    return hal::make_error(hal::ErrorCode::kConfig, where + ": " + std::string(what));
  }

  // The element's text, its surrounding whitespace trimmed; refused where it holds anything but text.
  hal::Result<std::string> text(const xmlNode* element) const {
    std::string text;
    for (const xmlNode* child = element->children; child; child = child->next) {
      if (child->type == XML_TEXT_NODE || child->type == XML_CDATA_SECTION_NODE) {
        if (child->content) text += reinterpret_cast<const char*>(child->content);
      } else if (child->type == XML_ENTITY_REF_NODE) {
        return refuse(child,
                      "<" + std::string(name_of(element)) + "> uses an entity reference; none is expanded");
      } else if (child->type != XML_COMMENT_NODE && child->type != XML_PI_NODE) {
        return refuse(child, "<" + std::string(name_of(element)) + "> must hold only text");
      }
    }
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return std::string();
    return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
  }

  // The one child element `name` of `parent`; refused where it is missing or repeated.
  hal::Result<const xmlNode*> only_child(const xmlNode* parent, std::string_view name) const {
    const xmlNode* found = nullptr;
    for (const xmlNode* child = parent->children; child; child = child->next) {
      if (!is_element(child, name)) continue;
      if (found)
        return refuse(child,
                      "more than one <" + std::string(name) + "> in <" + std::string(name_of(parent)) + ">");
      found = child;
    }
    if (!found)
      return refuse(parent, "<" + std::string(name_of(parent)) + "> has no <" + std::string(name) + ">");
    return found;
  }

  hal::Result<TimePoint> time(const xmlNode* validity, std::string_view name) const {
    auto element = only_child(validity, name);
    if (!element) return tl::unexpected(element.error());
    auto value = text(*element);
    if (!value) return tl::unexpected(value.error());
    const std::optional<TimePoint> time = parse_xml_time(*value);
    if (!time)
      return refuse(*element, "<" + std::string(name) + "> '" + *value +
                                  "' is not a time YYYY-MM-DDTHH:MM:SS (UTC, years 1970-2199)");
    return *time;
  }

  // Every <topics><topic> of a <publish> or <subscribe>.
  hal::Status topics(const xmlNode* criteria, std::vector<std::string>& out) const {
    for (const xmlNode* list = criteria->children; list; list = list->next) {
      if (!is_element(list, "topics")) continue;
      for (const xmlNode* topic = list->children; topic; topic = topic->next) {
        if (!is_element(topic, "topic")) continue;
        auto name = text(topic);
        if (!name) return tl::unexpected(name.error());
        if (name->empty()) return refuse(topic, "an empty <topic>");
        out.push_back(std::move(*name));
      }
    }
    return {};
  }

  hal::Result<PermissionsGrant> grant(const xmlNode* element) const {
    PermissionsGrant grant;
    const XmlStringPtr name(xmlGetProp(element, reinterpret_cast<const xmlChar*>("name")));
    if (!name) return refuse(element, "<grant> has no name attribute");
    grant.name = reinterpret_cast<const char*>(name.get());

    auto subject = only_child(element, "subject_name");
    if (!subject) return tl::unexpected(subject.error());
    auto subject_text = text(*subject);
    if (!subject_text) return tl::unexpected(subject_text.error());
    if (subject_text->empty()) return refuse(*subject, "an empty <subject_name>");
    grant.subject_name = std::move(*subject_text);

    auto validity = only_child(element, "validity");
    if (!validity) return tl::unexpected(validity.error());
    auto not_before = time(*validity, "not_before");
    if (!not_before) return tl::unexpected(not_before.error());
    auto not_after = time(*validity, "not_after");
    if (!not_after) return tl::unexpected(not_after.error());
    grant.not_before = *not_before;
    grant.not_after = *not_after;

    for (const xmlNode* rule = element->children; rule; rule = rule->next) {
      if (is_element(rule, "deny_rule")) return refuse(rule, "a <deny_rule>: ravon reads allow rules only");
      if (!is_element(rule, "allow_rule")) continue;
      for (const xmlNode* criteria = rule->children; criteria; criteria = criteria->next) {
        std::vector<std::string>* out = is_element(criteria, "publish")     ? &grant.publish
                                        : is_element(criteria, "subscribe") ? &grant.subscribe
                                                                            : nullptr;
        if (!out) continue;
        if (auto read = topics(criteria, *out); !read) return tl::unexpected(read.error());
      }
    }

    auto default_rule = only_child(element, "default");
    if (!default_rule) return tl::unexpected(default_rule.error());
    auto default_text = text(*default_rule);
    if (!default_text) return tl::unexpected(default_text.error());
    if (*default_text != "DENY" && *default_text != "ALLOW")
      return refuse(*default_rule, "<default> must be DENY or ALLOW, not '" + *default_text + "'");
    grant.default_rule = std::move(*default_text);
    return grant;
  }

 private:
  const std::string& source_;
};

}  // namespace

hal::Result<std::vector<PermissionsGrant>> read_permissions_xml(std::string_view xml,
                                                                const std::string& source) {
  const Reader reader(source);
  if (xml.size() > static_cast<std::size_t>(INT_MAX))
    return reader.refuse(nullptr, "too large for a permissions document");
  const QuietGenericErrors quiet;
  const ParserContextPtr context(xmlNewParserCtxt());
  if (!context) return reader.refuse(nullptr, "cannot start the XML parser");
  // No XML_PARSE_NOENT (entities stay unexpanded), no DTD loading, no network; libxml2's own printing of
  // errors is off, the error goes into the message.
  const DocumentPtr document(xmlCtxtReadMemory(context.get(), xml.data(), static_cast<int>(xml.size()),
                                               nullptr, nullptr,
                                               XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
  if (!document) {
    const xmlError* error = xmlCtxtGetLastError(context.get());
    std::string what = "not well-formed XML";
    if (error && error->message) {
      what = "line " + std::to_string(error->line) + ": " + error->message;
      while (!what.empty() && what.back() == '\n') what.pop_back();
    }
    return reader.refuse(nullptr, what);
  }
  if (document->intSubset || document->extSubset) return reader.refuse(nullptr, "a DTD is not allowed");

  const xmlNode* root = xmlDocGetRootElement(document.get());
  if (!root || !is_element(root, "dds")) return reader.refuse(root, "the root element is not <dds>");
  auto permissions = reader.only_child(root, "permissions");
  if (!permissions) return tl::unexpected(permissions.error());
  std::vector<PermissionsGrant> grants;
  for (const xmlNode* child = (*permissions)->children; child; child = child->next) {
    if (!is_element(child, "grant")) continue;
    auto grant = reader.grant(child);
    if (!grant) return tl::unexpected(grant.error());
    grants.push_back(std::move(*grant));
  }
  if (grants.empty()) return reader.refuse(*permissions, "<permissions> has no <grant>");
  return grants;
}

}  // namespace ravon::drivers::dds::keystore
