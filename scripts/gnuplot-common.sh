# Sourced by the plot scripts: what their gnuplot programs share.

# A text inside gnuplot's single quotes (a single quote is doubled there). A newline would end
# the gnuplot command and start another from the rest of the text (a path could then run
# `system(...)`): gnuplot_text_ok refuses it first, for every text a script hands to gq.
gq() { printf "%s" "${1//\'/\'\'}"; }
gnuplot_text_ok() {
  local text
  for text in "$@"; do
    case "$text" in
      *$'\n'*|*$'\r'*) echo "$0: a path, label or title cannot hold a newline: '$text'" >&2; exit 2 ;;
    esac
  done
}

# gnuplot_output FORMAT WIDTH HEIGHT FILE: the terminal and output lines for png or svg; the
# same drawing goes to both.
gnuplot_output() {
  if [ "$1" = png ]; then
    echo "set terminal pngcairo size $2,$3 noenhanced font ',10'"
  else
    echo "set terminal svg size $2,$3 noenhanced font 'sans,10' background '#ffffff'"
  fi
  echo "set output '$(gq "$4")'"
}
