# SPDX-License-Identifier: GPL-3.0-or-later
# One folder per interpreter area, each with its own test executable.
add_subdirectory(check)
add_subdirectory(export)
add_subdirectory(core)
add_subdirectory(session)
add_subdirectory(trace)
