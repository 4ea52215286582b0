# The Debian package obs-track (cd build && cpack -G DEB; docs/guide/installing.md), made to pass
# lintian (scripts/test-install.sh runs it): Debian's name rules (no underscore: the package is
# obs-track, its program stays obs_track), a DEP-5 copyright file, a changelog and a manual page
# generated at build time, stripped binaries, root-owned 755/644 files, and dependencies from
# the linked libraries (dpkg-shlibdeps) plus the Python that the compiled module is built for.
# Included last by the top-level CMakeLists.txt, after python/ has said whether it builds.

set(OBS_TRACK_DEB_NAME obs-track)
# The project's maintainers, as in its commits.
set(OBS_TRACK_DEB_MAINTAINER "Obstrack maintainers <maintainers@users.noreply.obstrack.example>")
set(OBS_TRACK_DEB_PREFIX /usr)
set(_deb_out ${PROJECT_BINARY_DIR}/packaging)

# /usr/share/doc/obs-track/copyright: machine-readable (DEP-5), the licence of LICENSE.
install(FILES ${CMAKE_CURRENT_LIST_DIR}/debian/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The changelog of a native package (its version has no Debian revision) is
# /usr/share/doc/obs-track/changelog.gz, in Debian's format: one entry for the version of
# project() above, dated when the tree is configured (or SOURCE_DATE_EPOCH), compressed at build
# time as gzip -9n (no name or time stamp in the header). The program's own history is
# CHANGELOG.md beside it.
string(TIMESTAMP OBS_TRACK_DEB_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
string(TIMESTAMP OBS_TRACK_DEB_DAY "%Y-%m-%d" UTC)
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/changelog.in ${_deb_out}/changelog @ONLY)
find_program(OBS_TRACK_GZIP gzip REQUIRED)
add_custom_command(OUTPUT ${_deb_out}/changelog.gz
  COMMAND ${OBS_TRACK_GZIP} -9nkf ${_deb_out}/changelog
  DEPENDS ${_deb_out}/changelog VERBATIM)
set(_deb_generated ${_deb_out}/changelog.gz)
install(FILES ${_deb_out}/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# man 1 obs_track: from the program's own --help and each subcommand's (scripts/gen-manpage.py,
# the standard library only), regenerated whenever the program is relinked.
if(NOT DEFINED OBS_TRACK_MAN_PYTHON)
  if(EXISTS /usr/bin/python3)
    set(OBS_TRACK_MAN_PYTHON /usr/bin/python3)
  else()
    find_program(OBS_TRACK_MAN_PYTHON python3)
  endif()
endif()
if(OBS_TRACK_MAN_PYTHON)
  add_custom_command(OUTPUT ${_deb_out}/obs_track.1.gz
    COMMAND ${OBS_TRACK_MAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/gen-manpage.py $<TARGET_FILE:obs_track>
            -o ${_deb_out}/obs_track.1.gz --version ${PROJECT_VERSION} --date ${OBS_TRACK_DEB_DAY}
            --docdir ${OBS_TRACK_DEB_PREFIX}/${CMAKE_INSTALL_DOCDIR}
            --datadir ${OBS_TRACK_DEB_PREFIX}/${CMAKE_INSTALL_DATADIR}/obs_track
    DEPENDS obs_track ${PROJECT_SOURCE_DIR}/scripts/gen-manpage.py VERBATIM)
  list(APPEND _deb_generated ${_deb_out}/obs_track.1.gz)
  install(FILES ${_deb_out}/obs_track.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "obs_track: no python3, so no manual page (scripts/gen-manpage.py)")
endif()
add_custom_target(obs_track_debian_files ALL DEPENDS ${_deb_generated})

set(CPACK_PACKAGE_NAME ${OBS_TRACK_DEB_NAME})
set(CPACK_DEBIAN_PACKAGE_NAME ${OBS_TRACK_DEB_NAME})
set(CPACK_PACKAGE_VENDOR "obs_track maintainers")
set(CPACK_PACKAGE_CONTACT "${OBS_TRACK_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${OBS_TRACK_DEB_MAINTAINER}")
# obs-track_<version>_<arch>.deb
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "simulator for observability-aware range-only target tracking")
# The extended description: CPack indents it and writes " ." for the empty lines. (No double
# quotes in it: CPack's re-encoding turns the spaces between them into semicolons.)
set(CPACK_PACKAGE_DESCRIPTION [=[
obs_track simulates robots that measure only their range to a moving target
and estimate their own position with an extended Kalman filter. Driven
straight at the target, range alone stops telling a tracker where it is; a
control barrier function (CBF), enforced by a small quadratic program that
changes a nominal tracking controller as little as possible, keeps the
problem observable. Vehicles: a planar unicycle, a 3D gliding robotic fish,
an AUV and an ROV.

The command-line program obs_track runs one scenario file (YAML) or many
over seeds, writes CSV summaries and time series, reproduces the tables of
the paper 'Incorporating Observability via Control Barrier Functions with
Application to Range-based Target Tracking', and runs resumable, sharded
parameter sweeps (a Slurm job-array script is included). The bundled
scenarios and commented configs are in /usr/share/obs_track.

The Python 3 module obs_track runs the simulator without files in between,
reads its outputs into pandas and draws its figures.]=])
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends: the run-time libraries of the linked ones (dpkg-shlibdeps, which needs file and
# dpkg-dev) and, when the Python package is built, the Python whose ABI its compiled module has
# and numpy (python/CMakeLists.txt sets OBS_TRACK_PYTHON_DEB_DEPENDS and says why).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(OBS_TRACK_PYTHON_DEB_DEPENDS)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${OBS_TRACK_PYTHON_DEB_DEPENDS}")
endif()
# The Python package's readers and figures (python3 -m obs_track.plot) use these.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-pandas, python3-matplotlib, python3-yaml")
# With the Python package: postinst byte-compiles it and prerm removes the byte-code (as
# dh_python3's py3compile and py3clean do), so that removing the package leaves no directory.
if(OBS_TRACK_PYTHON_DEB_DEPENDS)
  set(OBS_TRACK_DEB_PYTHON_DIR ${OBS_TRACK_DEB_PREFIX}/${OBS_TRACK_PYTHON_INSTALL_DIR}/obs_track)
  foreach(script postinst prerm)
    configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/${script}.in ${_deb_out}/${script} @ONLY)
  endforeach()
  set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${_deb_out}/postinst ${_deb_out}/prerm)
  # Maintainer scripts 0755, the other control files 0644, whatever the umask.
  set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
endif()
set(CPACK_STRIP_FILES ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_PACKAGING_INSTALL_PREFIX ${OBS_TRACK_DEB_PREFIX})
set(CPACK_GENERATOR DEB)
include(CPack)
