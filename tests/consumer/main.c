/* A C program outside the matgraph tree, built against the installed package (tests/consumer) or
   with matgraph as a subproject (tests/subproject). */
#include <matgraph.h>
#include <stdio.h>

int main(int argc, char** argv) {
  mg_graph* g = NULL;
  if (argc < 2) return 2;
  if (mg_graph_load(argv[1], &g) != MG_OK) {
    fprintf(stderr, "load failed: %s\n", mg_last_error());
    return 1;
  }
  printf("matgraph %s (C): %d nodes\n", mg_version(), (int)mg_graph_node_count(g));
  mg_graph_free(g);
  return 0;
}
