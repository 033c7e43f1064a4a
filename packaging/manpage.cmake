# Writes polywall.1 from the binary's own --help texts (the top-level one, then each command's), so the
# man page says exactly what --help says.
# Run as: cmake -DPOLYWALL_EXE=... -DOUT=... -DVERSION=... -P manpage.cmake

function(help_text out)
  execute_process(COMMAND ${POLYWALL_EXE} ${ARGN} --help OUTPUT_VARIABLE text RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "polywall ${ARGN} --help exited ${rc}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The text as roff, verbatim: backslashes escaped, and no line taken for a request.
function(roff_block out text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} ".nf\n${text}.fi\n" PARENT_SCOPE)
endfunction()

help_text(top)
string(REGEX MATCH "^[^\n]*" title "${top}")
string(REGEX REPLACE "^polywall: " "" summary "${title}")
# The commands are the lines "  NAME ..." of the "commands:" section.
string(REGEX MATCH "\ncommands:\n(  [^\n]*\n)+" section "${top}")
string(REGEX MATCHALL "\n  [a-z]+ " names "${section}")

roff_block(body "${top}")
set(page ".TH POLYWALL 1 \"\" \"polywall ${VERSION}\" \"User Commands\"\n.SH NAME\npolywall \\- ${summary}\n")
string(APPEND page ".SH SYNOPSIS\n.B polywall\n.I COMMAND\n[\n.I OPTIONS\n]\n.SH DESCRIPTION\n${body}")
string(APPEND page ".SH COMMANDS\n")
foreach(n ${names})
  string(STRIP "${n}" n)
  help_text(text ${n})
  roff_block(block "${text}")
  string(APPEND page ".SS \"polywall ${n}\"\n${block}")
endforeach()
string(APPEND page ".SH FILES\n.TP\n.I PREFIX/share/polywall/scenarios/paper-*.json\n"
       "the paper's two scenarios, which \\fBpolywall report\\fR reports when given none\n"
       ".TP\n.I PREFIX/share/polywall/fonts.conf\nthe renderer's private font configuration (DejaVu only)\n")
file(WRITE ${OUT}.tmp "${page}")
file(RENAME ${OUT}.tmp ${OUT})
