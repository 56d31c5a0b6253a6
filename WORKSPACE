# VA-MRMP: vector-accelerated multi-robot motion planning.
#
# Offline by design: every external dependency is a Debian package (see
# tools/setup.sh) wrapped by third_party/repositories.bzl. A workspace that
# depends on us repeats the two lines below after declaring @vamrmp.
workspace(name = "vamrmp")

load("//third_party:repositories.bzl", "vamrmp_dependencies")

vamrmp_dependencies()
