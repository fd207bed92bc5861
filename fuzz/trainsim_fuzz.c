/*
 * libFuzzer harness for trainsim's input handling: the input (after its
 * first byte, which picks the role) is the track file, the consist file,
 * a vehicle parameter file or the gap reference of a dynamic run.  A
 * lumped model and a 20 ms run keep each input fast.
 * tool: trainsim
 */
#include "tool_harness.h"

int trainsim_main(int argc, char **argv);

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *argv[16];
	int st, n = 0;

	if (size < 1)
		return 0;
	fuzz_input(data + 1, size - 1, 0);
	argv[n++] = "trainsim";
	argv[n++] = "--model";
	argv[n++] = "lumped";
	argv[n++] = "--duration";
	argv[n++] = "0.02";
	argv[n++] = "--no-noise";
	switch (data[0] & 3) {
	case 0:
		argv[n++] = "--train";
		argv[n++] = "coupled";
		argv[n++] = "--track";
		break;
	case 1:
		argv[n++] = "--train";
		argv[n++] = "coupled";
		argv[n++] = "--consist";
		break;
	case 2:
		argv[n++] = "--train";
		argv[n++] = "coupled";
		argv[n++] = "--vehicle";
		break;
	default:
		argv[n++] = "--train";
		argv[n++] = "dynamic";
		break;
	}
	argv[n++] = fuzz_path;
	argv[n] = NULL;
	st = fuzz_run(trainsim_main, argv);
	CHECK(st != 2);
	return 0;
}
