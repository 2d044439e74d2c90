from tests.postprocessing.fixtures import autopilot_file, loaded, result_files  # noqa: F401
