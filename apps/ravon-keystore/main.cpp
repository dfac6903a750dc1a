// ravon-keystore: makes and checks the DDS Security keystore (SROS2 layout) that ravon's programs use
// (ROS_SECURITY_KEYSTORE, ROS_SECURITY_ENCLAVE).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <map>

#include "commands.hpp"

namespace app = ravon::keystore_app;
namespace ks = ravon::drivers::dds::keystore;

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_st("ravon-keystore"));
  spdlog::set_pattern("%^%l%$: %v");

  CLI::App cli{"Make and check a DDS Security keystore (SROS2 layout) for Cyclone DDS"};
  cli.require_subcommand(1);

  std::string keystore;
  std::string enclave;

  auto* create =
      cli.add_subcommand("create", "Make a keystore: the identity and permissions CAs and the governance");
  ks::KeystoreOptions keystore_options;
  int ca_days = static_cast<int>(keystore_options.ca_validity.count());
  create->add_option("KEYSTORE", keystore, "Folder to make (new or empty)")->required();
  create
      ->add_option(
          "--protection", keystore_options.protection,
          "Protection of discovery, liveliness and data: encrypt, sign or none (authenticated, in clear)")
      ->transform(
          CLI::CheckedTransformer(std::map<std::string, ks::Protection>{{"encrypt", ks::Protection::kEncrypt},
                                                                        {"sign", ks::Protection::kSign},
                                                                        {"none", ks::Protection::kNone}},
                                  CLI::ignore_case))
      ->default_str("encrypt");
  create->add_option("--ca-days", ca_days, "Days the CAs are valid")
      ->check(CLI::Range(1, 36500))
      ->capture_default_str();

  auto* create_enclave = cli.add_subcommand(
      "create-enclave", "Add (or replace) an enclave: its key, certificate and signed permissions");
  app::CreateEnclaveRequest request;
  create_enclave->add_option("KEYSTORE", request.keystore, "The keystore")
      ->required()
      ->check(CLI::ExistingDirectory);
  create_enclave->add_option("ENCLAVE", request.enclave, "Enclave name, e.g. /ravon/vo")->required();
  create_enclave
      ->add_option(
          "--for", request.presets,
          "Grant what this ravon program needs: ravon-vo (subscribe /odom; publish /vo/*, /tf, /local_map) "
          "or ravon-odom-node (publish /odom, /time_health)")
      ->check(CLI::IsMember(
          std::vector<std::string>{std::string(app::kVoPreset), std::string(app::kOdomNodePreset)}));
  create_enclave->add_option("--publish", request.extra.publish,
                             "A ROS 2 topic to publish (a trailing * for a namespace)");
  create_enclave->add_option("--subscribe", request.extra.subscribe, "A ROS 2 topic to subscribe to");
  create_enclave->add_option("--days", request.days, "Days the certificate and permissions are valid")
      ->check(CLI::Range(1, 36500))
      ->capture_default_str();

  auto* list = cli.add_subcommand("list", "Print each enclave's subject, validity and topics (checked)");
  list->add_option("KEYSTORE", keystore, "The keystore")->required();

  auto* check =
      cli.add_subcommand("check", "Check an enclave's files as DDS Security will; print ok or what is wrong");
  check->add_option("KEYSTORE", keystore, "The keystore")->required();
  check->add_option("ENCLAVE", enclave, "Enclave name, e.g. /ravon/vo")->required();

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11 prints the help or the usage error; a usage error exits with 2, as most tools' do.
    return cli.exit(error) == 0 ? 0 : 2;
  }

  if (*create) {
    keystore_options.ca_validity = std::chrono::days{ca_days};
    return app::create(keystore, keystore_options);
  }
  if (*create_enclave) {
    if (request.presets.empty() && request.extra.publish.empty() && request.extra.subscribe.empty()) {
      spdlog::error("create-enclave {}: no grants; give --for, --publish or --subscribe", request.enclave);
      return 1;
    }
    return app::create_enclave(request);
  }
  if (*list) return app::list(keystore);
  return app::check(keystore, enclave);
}
