"""Unit tests of result_files (run by ctest: python_result_scripts)."""
import os
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from result_files import ResultFileError, read_json, read_rows  # noqa: E402


class ReadJsonTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.folder.name, "test.json")

    def tearDown(self):
        self.folder.cleanup()

    def write(self, text):
        with open(self.path, "w") as f:
            f.write(text)

    def error(self, read, *keys):
        with self.assertRaises(ResultFileError) as caught:
            read(self.path, *keys)
        return str(caught.exception)

    def test_a_valid_file_is_read(self):
        self.write('{"test_mean": -0.5, "test_rewards": [-0.4, -0.6]}')
        self.assertEqual(read_json(self.path, "test_mean")["test_rewards"], [-0.4, -0.6])

    def test_a_truncated_file_names_the_file(self):
        self.write('{"test_mean": -0.5, "test_rew')
        self.assertIn(self.path, self.error(read_json, "test_mean"))

    def test_a_missing_key_is_named(self):
        self.write('{"test_mean": -0.5}')
        self.assertIn("missing key(s) test_rewards", self.error(read_json, "test_rewards"))

    def test_a_nan_literal_is_rejected(self):
        self.write('{"test_mean": NaN}')
        self.assertIn("non-finite number NaN", self.error(read_json, "test_mean"))

    def test_a_null_among_the_values_is_rejected_with_its_key(self):
        self.write('{"test_mean": -0.5, "test_rewards": [-0.4, null]}')
        self.assertIn("test_rewards: null", self.error(read_json, "test_rewards"))

    def test_a_row_without_a_key_names_its_index(self):
        self.write('{"rows": [{"controller": "PI", "mean": -1}, {"controller": "oracle1"}]}')
        self.assertIn("rows[1]: missing key(s) mean", self.error(read_rows, "controller", "mean"))

    def test_rows_that_are_not_a_list_are_rejected(self):
        self.write('{"rows": 3}')
        self.assertIn("rows: not a list", self.error(read_rows, "controller"))


if __name__ == "__main__":
    unittest.main()
