// The ELF checks before dlopen (detail/elf_check.hpp).
#include "quadfault/matrix/detail/elf_check.hpp"

#include <elf.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>
#include <type_traits>

namespace quadfault::matrix::detail {

namespace {

// This build's own ELF kind: a plugin of another class or byte order cannot be loaded, and its
// headers could not be read as this host's structures below.
constexpr bool kHost64 = sizeof(void*) == 8;
using ElfHeader = std::conditional_t<kHost64, Elf64_Ehdr, Elf32_Ehdr>;
using ElfSegment = std::conditional_t<kHost64, Elf64_Phdr, Elf32_Phdr>;
constexpr unsigned char kHostClass = kHost64 ? ELFCLASS64 : ELFCLASS32;
constexpr unsigned char kHostByteOrder = std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;

}  // namespace

/// What makes the file no shared library this process can map, empty if nothing. dlopen's message
/// for a file without the ELF magic varies, and it maps a loadable segment that ends past the end of
/// a truncated file, so that touching it kills the process with SIGBUS instead of failing. Checked
/// (ELF gABI: the header, then e_phnum program headers at e_phoff, each PT_LOAD segment's p_filesz
/// bytes at p_offset): the magic, this host's class and byte order, a shared object (ET_DYN), the
/// program header table and every loadable segment with file contents within the file. Section
/// headers are not needed to load and are not checked; dlopen reports a wrong machine itself.
std::string elf_problem(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t size_B = std::filesystem::file_size(file, ec);
  std::ifstream in(file, std::ios::binary);
  ElfHeader header{};
  in.read(reinterpret_cast<char*>(&header), sizeof header);
  if (ec || !in || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0) return "not a shared library (no ELF header)";
  if (header.e_ident[EI_CLASS] != kHostClass || header.e_ident[EI_DATA] != kHostByteOrder)
    return "an ELF file of another class or byte order (EI_CLASS " + std::to_string(header.e_ident[EI_CLASS]) +
           ", EI_DATA " + std::to_string(header.e_ident[EI_DATA]) + ") than this " + (kHost64 ? "64" : "32") +
           "-bit build";
  if (header.e_type != ET_DYN) return "not a shared library (ELF type " + std::to_string(header.e_type) + ")";
  if (header.e_phentsize != sizeof(ElfSegment))
    return "damaged: program headers of " + std::to_string(header.e_phentsize) + " bytes, not " +
           std::to_string(sizeof(ElfSegment));
  // [offset, offset + length) lies within the file (written so that no sum can wrap).
  const auto within = [&](std::uintmax_t offset_B, std::uintmax_t length_B) {
    return offset_B <= size_B && length_B <= size_B - offset_B;
  };
  const auto truncated = [&](const std::string& part, std::uintmax_t offset_B, std::uintmax_t length_B) {
    return "truncated or damaged: its " + part + " (" + std::to_string(length_B) + " bytes at byte " +
           std::to_string(offset_B) + ") ends past the end of the " + std::to_string(size_B) + "-byte file";
  };
  const std::uintmax_t program_headers_B = std::uintmax_t{header.e_phnum} * sizeof(ElfSegment);
  if (!within(header.e_phoff, program_headers_B)) return truncated("program header table", header.e_phoff, program_headers_B);
  in.seekg(static_cast<std::streamoff>(header.e_phoff));
  for (unsigned i = 0; i < header.e_phnum; ++i) {
    ElfSegment segment{};
    in.read(reinterpret_cast<char*>(&segment), sizeof segment);
    if (!in) return truncated("program header table", header.e_phoff, program_headers_B);
    // A segment of memory only (p_filesz 0, e.g. .bss alone) maps nothing of the file, wherever its offset.
    if (segment.p_type == PT_LOAD && segment.p_filesz > 0 && !within(segment.p_offset, segment.p_filesz))
      return truncated("loadable segment " + std::to_string(i), segment.p_offset, segment.p_filesz);
  }
  return {};
}

}  // namespace quadfault::matrix::detail
