// detail::elf_problem on ELF files written byte by byte (the host's class and byte order, <link.h>'s
// ElfW): a header and its program headers per the ELF gABI, then padding to the file's size. The
// expected verdicts follow from the gABI's layout, not from the checker: a loadable segment maps
// p_filesz bytes from p_offset, and nothing else of the file is read to load it.
#include <gtest/gtest.h>
#include <link.h>
#include <unistd.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "quadfault/matrix/detail/elf_check.hpp"

namespace fs = std::filesystem;

namespace {

constexpr unsigned char kHostClass = sizeof(void*) == 8 ? ELFCLASS64 : ELFCLASS32;
constexpr unsigned char kHostByteOrder = std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;

ElfW(Ehdr) shared_object_header(std::size_t segments) {
  ElfW(Ehdr) h{};
  std::memcpy(h.e_ident, ELFMAG, SELFMAG);
  h.e_ident[EI_CLASS] = kHostClass;
  h.e_ident[EI_DATA] = kHostByteOrder;
  h.e_ident[EI_VERSION] = EV_CURRENT;
  h.e_type = ET_DYN;
  h.e_version = EV_CURRENT;
  h.e_phoff = sizeof(ElfW(Ehdr));
  h.e_phentsize = sizeof(ElfW(Phdr));
  h.e_phnum = static_cast<ElfW(Half)>(segments);
  h.e_ehsize = sizeof(ElfW(Ehdr));
  return h;
}

ElfW(Phdr) segment(ElfW(Word) type, std::uint64_t offset_B, std::uint64_t file_B) {
  ElfW(Phdr) p{};
  p.p_type = type;
  p.p_offset = static_cast<decltype(p.p_offset)>(offset_B);
  p.p_filesz = static_cast<decltype(p.p_filesz)>(file_B);
  p.p_memsz = p.p_filesz + 64;
  return p;
}

class ElfCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/quadfault-elf-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The header, the segments' headers, then zeros up to size_B bytes; elf_problem of that file.
  std::string problem_of(const ElfW(Ehdr)& header, const std::vector<ElfW(Phdr)>& segments, std::size_t size_B) {
    std::string bytes(reinterpret_cast<const char*>(&header), sizeof header);
    for (const ElfW(Phdr)& s : segments) bytes.append(reinterpret_cast<const char*>(&s), sizeof s);
    bytes.resize(std::max(bytes.size(), size_B));
    return problem_of_bytes(bytes);
  }
  std::string problem_of_bytes(const std::string& bytes) {
    const fs::path file = (dir_ / std::to_string(files_++)).replace_extension(".so");
    std::ofstream(file, std::ios::binary) << bytes;
    return quadfault::matrix::detail::elf_problem(file);
  }

  fs::path dir_;
  int files_ = 0;
};

// 64 + 2 x 56 = 176 bytes of headers in a 64-bit file; the files below are 4096 bytes.
constexpr std::size_t kSize_B = 4096;

TEST_F(ElfCheck, ASharedObjectWhoseSegmentsLieInTheFilePasses) {
  EXPECT_EQ(problem_of(shared_object_header(2), {segment(PT_LOAD, 0, 2048), segment(PT_LOAD, 2048, 2048)}, kSize_B), "");
}

TEST_F(ElfCheck, ALoadableSegmentPastTheEndIsTruncated) {
  // 1000 + 4000 > 4096: mapped, the pages past the end would fault (SIGBUS) when touched.
  EXPECT_EQ(problem_of(shared_object_header(2), {segment(PT_LOAD, 0, 1000), segment(PT_LOAD, 1000, 4000)}, kSize_B),
            "truncated or damaged: its loadable segment 1 (4000 bytes at byte 1000) ends past the end of the 4096-byte file");
  // An offset near 2^64 with a small length: the end wraps in 64 bits, and is still past the end.
  EXPECT_NE(problem_of(shared_object_header(1), {segment(PT_LOAD, std::numeric_limits<std::uint64_t>::max() - 10, 100)}, kSize_B)
                .find("truncated or damaged: its loadable segment 0"),
            std::string::npos);
}

TEST_F(ElfCheck, WhatIsNotMappedFromTheFileIsNotChecked) {
  // A loadable segment of memory only (p_filesz 0, .bss alone, as lld can write it) past the end,
  // and a non-loadable header (PT_NOTE) past the end: the loader maps no bytes of either.
  EXPECT_EQ(problem_of(shared_object_header(3),
                       {segment(PT_LOAD, 0, 4096), segment(PT_LOAD, 12288, 0), segment(PT_NOTE, 8192, 32)}, kSize_B),
            "");
  // Section headers are not needed to load: an e_shoff past the end passes.
  ElfW(Ehdr) header = shared_object_header(1);
  header.e_shoff = 100000;
  header.e_shnum = 30;
  header.e_shentsize = sizeof(ElfW(Shdr));
  EXPECT_EQ(problem_of(header, {segment(PT_LOAD, 0, 4096)}, kSize_B), "");
}

TEST_F(ElfCheck, AProgramHeaderTablePastTheEndIsTruncated) {
  // 100 headers of 56 bytes at 64: 5664 bytes, past the 4096-byte file.
  ElfW(Ehdr) header = shared_object_header(100);
  const std::size_t table_B = 100 * sizeof(ElfW(Phdr));
  EXPECT_EQ(problem_of(header, {}, kSize_B),
            "truncated or damaged: its program header table (" + std::to_string(table_B) + " bytes at byte " +
                std::to_string(sizeof(ElfW(Ehdr))) + ") ends past the end of the 4096-byte file");
}

TEST_F(ElfCheck, OtherFilesAreNamedForWhatTheyAre) {
  EXPECT_EQ(problem_of_bytes("name: not an ELF file\n"), "not a shared library (no ELF header)");
  EXPECT_EQ(problem_of_bytes(std::string(ELFMAG, SELFMAG)), "not a shared library (no ELF header)");  // no whole header
  ElfW(Ehdr) other_class = shared_object_header(1);
  other_class.e_ident[EI_CLASS] = kHostClass == ELFCLASS64 ? ELFCLASS32 : ELFCLASS64;
  EXPECT_NE(problem_of(other_class, {segment(PT_LOAD, 0, 4096)}, kSize_B).find("an ELF file of another class or byte order"),
            std::string::npos);
  ElfW(Ehdr) other_order = shared_object_header(1);
  other_order.e_ident[EI_DATA] = kHostByteOrder == ELFDATA2LSB ? ELFDATA2MSB : ELFDATA2LSB;
  EXPECT_NE(problem_of(other_order, {segment(PT_LOAD, 0, 4096)}, kSize_B).find("an ELF file of another class or byte order"),
            std::string::npos);
  ElfW(Ehdr) object = shared_object_header(0);
  object.e_type = ET_REL;
  EXPECT_EQ(problem_of(object, {}, kSize_B), "not a shared library (ELF type 1)");
  ElfW(Ehdr) odd = shared_object_header(1);
  odd.e_phentsize = 12;
  EXPECT_EQ(problem_of(odd, {segment(PT_LOAD, 0, 4096)}, kSize_B),
            "damaged: program headers of 12 bytes, not " + std::to_string(sizeof(ElfW(Phdr))));
}

}  // namespace
