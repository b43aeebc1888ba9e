#include "oto/apps/provenance.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "oto/apps/build_info.hpp"

namespace oto::apps {

std::string file_sha256(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read");
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 is not available");
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    EVP_DigestUpdate(ctx.get(), buf, static_cast<size_t>(in.gcount()));
    if (in.eof()) break;
  }
  if (in.bad()) throw std::runtime_error(file.string() + ": read failed");
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  EVP_DigestFinal_ex(ctx.get(), digest, &size);
  std::string hex;
  char byte[3];
  for (unsigned int i = 0; i < size; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

json::Object build_json() {
  const BuildInfo& b = build_info();
  json::Object libraries;
  for (const auto& [name, version] : b.libraries) libraries.add(name, version);
  json::Object j;
  j.add("version", b.version).add("commit", b.commit).add_bool("uncommitted_changes", b.dirty).add("libraries", libraries);
  return j;
}

json::Object machine_json(const MachineInfo& m) {
  json::Object j;
  j.add("host", m.host)
      .add("cpu", m.cpu)
      .add("cores", static_cast<uint64_t>(m.cores))
      .add("memory_gib", m.memory_gib, 1)
      .add("os", m.os)
      .add("kernel", m.kernel)
      .add("compiler", m.compiler);
  return j;
}

}  // namespace oto::apps
