# Sourced by the build scripts: Ninja and ccache when they are there. Sets cmake_accel_args.
# ccache's directory is outside the tree ($CCACHE_DIR, by default ~/.cache/ccache), so a fresh
# clone on the same machine rebuilds from it; paths are taken relative to the checkout so that
# another clone hits the same entries, and the precompiled headers are cacheable with these
# sloppiness settings (ccache's manual, "Precompiled headers").
cmake_accel_args=()
if command -v ninja >/dev/null; then
  cmake_accel_args+=(-G Ninja)
fi
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=1
  export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
  cmake_accel_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
