# Sourced by the plot scripts: what their gnuplot programs share.

# A text inside gnuplot's single quotes (a single quote is doubled there).
gq() { printf "%s" "${1//\'/\'\'}"; }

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
