#include <algorithm>

#include "checked_enclave.hpp"
#include "enclave_name.hpp"
#include "files.hpp"
#include "layout.hpp"

namespace ravon::drivers::dds::keystore {

namespace {

// Every folder under enclaves/ that holds a permissions.p7s, as an enclave name ("/ravon/vo").
hal::Result<std::vector<std::string>> enclave_names(const std::filesystem::path& enclaves) {
  std::error_code error;
  if (!std::filesystem::is_directory(enclaves, error)) return file_error(enclaves, "missing: not a keystore");
  std::vector<std::string> names;
  std::filesystem::recursive_directory_iterator it(enclaves, error);
  for (; !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
    if (!it->is_directory(error) || !std::filesystem::exists(it->path() / "permissions.p7s", error)) continue;
    names.push_back("/" + it->path().lexically_relative(enclaves).generic_string());
  }
  if (error) return file_error(enclaves, "cannot list: " + error.message());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

hal::Result<std::vector<EnclaveSummary>> list_enclaves(const std::filesystem::path& root) {
  auto names = enclave_names(KeystoreLayout{root}.enclaves());
  if (!names) return tl::unexpected(names.error());
  const TimePoint now = std::chrono::system_clock::now();
  std::vector<EnclaveSummary> summaries;
  for (const std::string& name : *names) {
    auto checked = check_enclave(root, name, now);
    if (!checked) return tl::unexpected(checked.error());
    EnclaveSummary summary{.enclave = name,
                           .subject = checked->subject,
                           // The enclave works while both its certificate and its permissions are valid.
                           .not_after = std::min(checked->certificate_not_after, checked->grant.not_after),
                           .grants = {}};
    for (const std::string& topic : checked->grant.publish)
      summary.grants.publish.push_back(ros_topic_expression(topic));
    for (const std::string& topic : checked->grant.subscribe)
      summary.grants.subscribe.push_back(ros_topic_expression(topic));
    summaries.push_back(std::move(summary));
  }
  return summaries;
}

}  // namespace ravon::drivers::dds::keystore
