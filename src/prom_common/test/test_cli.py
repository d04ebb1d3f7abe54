"""Entry points turn a user's mistake into one line and a non-zero exit."""
from __future__ import annotations

from prom_common.cli import run_cli
from prom_common.errors import ConfigError


def _raises(exc: BaseException):
    def main(argv):
        raise exc
    return main


def test_prom_error_is_one_line_and_exit_1(capsys):
    assert run_cli(_raises(ConfigError('fps must be > 0, got 0')), []) == 1
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and 'error: fps must be > 0, got 0' in err


def test_missing_file_is_one_line_and_exit_1(capsys):
    def main(argv):
        open('/nonexistent/video.avi')
    assert run_cli(main, []) == 1
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and '/nonexistent/video.avi' in err


def test_success_returns_main_exit_code():
    assert run_cli(lambda argv: 0, []) == 0
    assert run_cli(lambda argv: 3 if argv == ['x'] else 0, ['x']) == 3
