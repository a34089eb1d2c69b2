"""bench/vtk_compare.py's own logic, without VTK or an X server: the --images folder it makes,
and the retries of a run whose X server goes away, with the sentence that names the case lost
when every try aborted. Run by ctest (bench.VtkCompare*) with Debian's python3."""

import os
import sys
import tempfile
import unittest
from pathlib import Path
from unittest import mock

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
import vtk_compare  # noqa: E402  (imports no VTK: vtk_side imports it inside its functions)


def fake_runs(outcomes):
    """A run_once for run_with_retries: run i notes outcomes[i]'s case, as the script under
    xvfb-run does, and ends with its exit code (-6: killed by SIGABRT)."""
    calls = []

    def run_once(attempt, progress):
        case, code = outcomes[attempt]
        calls.append(attempt)
        os.environ[vtk_compare.PROGRESS] = progress
        try:
            if case:
                vtk_compare.note_case("VTK's footprint check")  # an earlier case, overwritten
                vtk_compare.note_case(case)
        finally:
            del os.environ[vtk_compare.PROGRESS]
        return code, ["(EE) an X server's last words"]

    return run_once, calls


class RetriesTest(unittest.TestCase):
    def setUp(self):
        patcher = mock.patch.object(vtk_compare, "log")  # each retry's log line: not this test's output
        self.log = patcher.start()
        self.addCleanup(patcher.stop)

    def test_five_aborts_in_one_case_name_it_and_exit_non_zero(self):
        case = "VTK unsorted, 400000 splats, radius 4 px"
        run_once, calls = fake_runs([(case, -6)] * 5)
        with self.assertRaises(SystemExit) as exit:
            vtk_compare.run_with_retries(run_once)
        self.assertEqual(calls, [0, 1, 2, 3, 4])
        self.assertEqual(self.log.call_count, 5)
        self.assertIn("run 5 of 5 aborted in " + case, self.log.call_args[0][0])
        self.assertIn("the X server last wrote: (EE) an X server's last words", self.log.call_args[0][0])
        self.assertEqual(exit.exception.code,
                         "vtk_compare: VTK unsorted, 400000 splats, radius 4 px: the X server went away 5 times")

    def test_aborts_in_different_cases_name_each_with_its_count(self):
        unsorted, peeled = "VTK unsorted, 400000 splats, radius 4 px", "VTK depth peeling, 400000 splats, radius 2 px"
        run_once, _ = fake_runs([(unsorted, 134), (peeled, -6), (unsorted, -6), (None, -6), (unsorted, -6)])
        with self.assertRaises(SystemExit) as exit:
            vtk_compare.run_with_retries(run_once)
        self.assertEqual(exit.exception.code,
                         "vtk_compare: the X server went away 5 times, in " + unsorted + " (3); " + peeled +
                         " (1); the start, before the first case (1)")

    def test_a_run_that_finishes_after_aborts_gives_its_own_exit_code(self):
        for code in (0, 1):
            run_once, calls = fake_runs([("VTK head CT, fixed-point", -6)] * 2 + [("VTK head CT, smart-gpu", code)])
            self.assertEqual(vtk_compare.run_with_retries(run_once), code)
            self.assertEqual(calls, [0, 1, 2])

    def test_note_case_writes_nothing_outside_xvfb(self):
        os.environ.pop(vtk_compare.PROGRESS, None)
        vtk_compare.note_case("VTK head CT, fixed-point")  # no file named: nothing to write, no error


class ImagesFolderTest(unittest.TestCase):
    def test_a_missing_folder_is_made_with_its_parents(self):
        with tempfile.TemporaryDirectory() as tmp:
            folder = Path(tmp) / "new" / "images"
            vtk_compare.make_images_folder(str(folder))
            self.assertTrue(folder.is_dir())
            vtk_compare.make_images_folder(str(folder))  # there already: fine

    def test_a_folder_that_cannot_be_made_is_one_sentence_and_exit_non_zero(self):
        with tempfile.TemporaryDirectory() as tmp:
            blocker = Path(tmp) / "a_file"
            blocker.write_text("not a folder")
            with self.assertRaises(SystemExit) as exit:
                vtk_compare.make_images_folder(str(blocker / "images"))
            message = exit.exception.code
            self.assertIsInstance(message, str)  # sys.exit(str): printed, exit status 1
            self.assertTrue(message.startswith("vtk_compare: --images %s: the folder cannot be created (" %
                                               (blocker / "images")), message)


if __name__ == "__main__":
    unittest.main()
