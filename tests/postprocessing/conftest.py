from tests.postprocessing.fixtures import loaded, result_files  # noqa: F401
