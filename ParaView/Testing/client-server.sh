#!/usr/bin/env bash
# pvserver on 2 MPI ranks, a client script connected to it, both must end well.
#   client-server.sh MPIRUN PVSERVER CLIENT SCRIPT ARGS... (--server is added)
set -u
mpirun=$1 pvserver=$2 client=$3 script=$4
shift 4
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# Port 0: the server picks a free port and prints it.
"$mpirun" -np 2 "$pvserver" --server-port=0 > "$log" 2>&1 &
server=$!
port=""
for _ in $(seq 1 120); do
  port=$(sed -n 's/^Accepting connection(s): .*:\([0-9][0-9]*\)$/\1/p' "$log")
  [ -n "$port" ] && break
  kill -0 "$server" 2>/dev/null || break
  sleep 0.5
done
if [ -z "$port" ]; then
  echo "client-server: pvserver did not start:" >&2
  cat "$log" >&2
  kill "$server" 2>/dev/null
  exit 1
fi
"$client" "$script" "$@" --server "localhost:$port"
client_rc=$?
# The server exits when its client disconnects.
wait "$server"
server_rc=$?
echo "client exit $client_rc, server exit $server_rc"
if [ "$client_rc" -ne 0 ] || [ "$server_rc" -ne 0 ]; then
  echo "client-server: the server's output:" >&2
  cat "$log" >&2
fi
[ "$client_rc" -eq 0 ] && [ "$server_rc" -eq 0 ]
