# Spack recipe for muppm (copy into a Spack repository as packages/muppm/package.py).
# Copyright (c) 2026, The muppm developers. SPDX-License-Identifier: BSD-3-Clause

from spack.package import *


class Muppm(CMakePackage):
    """Coupled micro-periporomechanics: a meshfree, peridynamic solver for unsaturated porous media
    (soils, rock) that breaks, branches and lets water flow through its cracks."""

    homepage = "https://github.com/muppm/muppm"
    git = "https://github.com/muppm/muppm.git"

    license("BSD-3-Clause")

    version("main", branch="main")
    version("0.2.0", tag="v0.2.0")

    variant("openmp", default=True, description="OpenMP threads in the loops over points")
    variant("native", default=False, description="Code for the build machine's vector units (-march=native)")
    # MPI comes with domain decomposition (not in 0.2.0); the variant arrives with it.

    depends_on("cmake@3.24:", type="build")
    depends_on("ninja", type="build")
    depends_on("eigen@3.3:")
    depends_on("yaml-cpp")
    depends_on("fmt")
    depends_on("cli11", type="build")
    depends_on("googletest", type="build")
    depends_on("py-numpy", type="run")
    depends_on("py-matplotlib", type="run")
    depends_on("py-pyyaml", type="run")
    depends_on("vtk+python", type="run")

    generator("ninja")

    def cmake_args(self):
        return [
            self.define_from_variant("MUPPM_OPENMP", "openmp"),
            self.define_from_variant("MUPPM_NATIVE", "native"),
            self.define("MUPPM_BENCH", False),
            self.define("MUPPM_TESTS", self.run_tests),
        ]
