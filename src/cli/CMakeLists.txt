# Shell completion and manual pages, made by the built binary from its own option definitions
# (`foldkit completion bash`, `foldkit man`, src/cli/cmd_shell_docs.cpp), and installed with it.
set(FOLDKIT_SHELL_DOCS ${CMAKE_BINARY_DIR}/share)
set(foldkit_completion ${FOLDKIT_SHELL_DOCS}/bash-completion/completions/foldkit)
set(foldkit_man_stamp ${FOLDKIT_SHELL_DOCS}/man/man1/foldkit.1)
add_custom_command(
  OUTPUT ${foldkit_completion} ${foldkit_man_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FOLDKIT_SHELL_DOCS}/bash-completion/completions
  COMMAND $<TARGET_FILE:foldkit> completion bash -o ${foldkit_completion}
  COMMAND $<TARGET_FILE:foldkit> man -o ${FOLDKIT_SHELL_DOCS}/man/man1
  DEPENDS foldkit
  COMMENT "foldkit: bash completion and manual pages from the option definitions"
  VERBATIM)
add_custom_target(foldkit_shell_docs ALL DEPENDS ${foldkit_completion} ${foldkit_man_stamp})

include(GNUInstallDirs)
install(TARGETS foldkit RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${foldkit_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(DIRECTORY ${FOLDKIT_SHELL_DOCS}/man/man1 DESTINATION ${CMAKE_INSTALL_MANDIR})
