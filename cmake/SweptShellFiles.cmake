# The shell completions (bash, zsh, fish) and the man page, swept(1),
# generated from the program's own command-line definitions by running the
# built program (`swept --generate-completions SHELL`, `swept --generate-man`;
# apps/swept/completions.cpp), so that they always list what --help lists;
# installed, with SWEPT_INSTALL, where each shell looks for them:
#
#   share/bash-completion/completions/swept
#   share/zsh/site-functions/_swept
#   share/fish/vendor_completions.d/swept.fish
#   share/man/man1/swept.1

set(swept_shell_dir ${PROJECT_BINARY_DIR}/share)
set(swept_shell_files
  ${swept_shell_dir}/bash-completion/completions/swept
  ${swept_shell_dir}/zsh/site-functions/_swept
  ${swept_shell_dir}/fish/vendor_completions.d/swept.fish
  ${swept_shell_dir}/man/man1/swept.1)
add_custom_command(OUTPUT ${swept_shell_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${swept_shell_dir}/bash-completion/completions
    ${swept_shell_dir}/zsh/site-functions ${swept_shell_dir}/fish/vendor_completions.d ${swept_shell_dir}/man/man1
  COMMAND swept --generate-completions bash -o ${swept_shell_dir}/bash-completion/completions/swept
  COMMAND swept --generate-completions zsh -o ${swept_shell_dir}/zsh/site-functions/_swept
  COMMAND swept --generate-completions fish -o ${swept_shell_dir}/fish/vendor_completions.d/swept.fish
  COMMAND swept --generate-man -o ${swept_shell_dir}/man/man1/swept.1
  DEPENDS swept
  COMMENT "Generating the shell completions and the man page of swept"
  VERBATIM)
add_custom_target(swept_shell_files ALL DEPENDS ${swept_shell_files})

if(SWEPT_INSTALL)
  install(FILES ${swept_shell_dir}/bash-completion/completions/swept
    DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  install(FILES ${swept_shell_dir}/zsh/site-functions/_swept DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
  install(FILES ${swept_shell_dir}/fish/vendor_completions.d/swept.fish
    DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
  install(FILES ${swept_shell_dir}/man/man1/swept.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
