#pragma once
// The output rule of every command (issue 19 A): no output may be one of the command's inputs or
// another of its outputs. Checked before any work, so that nothing is overwritten: a policy file
// written over the learning curves, a JUnit report over the results database, a checkpoint over
// the policy file.
#include <filesystem>
#include <string>
#include <vector>

namespace ecosim {

// A file a command reads or writes, with the key or option that names it ("record.out",
// "--junit", "training.policy", "policy:av_with_e", ...).
struct NamedFile {
  std::string key;
  std::filesystem::path path;
};

// Throws InputError "<key> (<path>) and <other key> (<path>) are the same file: ..." when an
// output is the same file as an input or as another output: the same path once canonical (as far
// as it exists), or, where both exist, the same file by device and inode (a hard link). Empty paths
// are ignored. Every named file that exists must be a regular file (after symlinks): a FIFO, a
// device or a directory is refused, naming its key.
void check_outputs_distinct(const std::vector<NamedFile>& outputs,
                            const std::vector<NamedFile>& inputs);

}  // namespace ecosim
