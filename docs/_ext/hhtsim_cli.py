"""Sphinx directive ``.. hhtsim-cli::``: the command-line reference, from the parser itself.

Each subcommand of :func:`hhtsim.cli.build_parser` becomes a section with its help text as
``hhtsim COMMAND --help`` prints it, so the page cannot drift from the options the program
takes.
"""

from __future__ import annotations

import argparse

from docutils import nodes
from sphinx.util.docutils import SphinxDirective


def _subcommands(parser: argparse.ArgumentParser) -> list[tuple[str, argparse.ArgumentParser, str]]:
    out = []
    for action in parser._actions:  # argparse keeps no public list of subparsers
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help or "" for a in action._choices_actions}
            for name, sub in action.choices.items():
                out.append((name, sub, helps.get(name, "")))
    return out


class HhtsimCli(SphinxDirective):
    has_content = False

    def run(self):
        from hhtsim.cli import build_parser

        import os

        os.environ["COLUMNS"] = "100"  # argparse wraps to the terminal: the same width on every build
        parser = build_parser()
        parser.formatter_class = argparse.RawDescriptionHelpFormatter
        top = nodes.section(ids=["hhtsim-command"])
        top += nodes.title(text="hhtsim")
        top += nodes.literal_block(text=parser.format_help())
        out = [top]
        for name, sub, help_text in _subcommands(parser):
            sec = nodes.section(ids=[f"hhtsim-{name}"])
            sec += nodes.title(text=f"hhtsim {name}")
            if help_text:
                sec += nodes.paragraph(text=help_text)
            sec += nodes.literal_block(text=sub.format_help())
            out.append(sec)
        return out


def setup(app):
    app.add_directive("hhtsim-cli", HhtsimCli)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
