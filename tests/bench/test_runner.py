"""The benchmark over folders: every planner, skipped malformed files, jobs, figures."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

from whichone.bench.report import to_json
from whichone.bench.runner import BenchConfig, run_bench
from whichone.scene_io import load_scene

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
PLANNERS = ("optimal", "greedy", "enumeration", "attr")


def test_optimal_succeeds_everywhere_and_asks_least() -> None:
    data = to_json(run_bench([EXAMPLES], BenchConfig(planners=PLANNERS)))
    figures = data["planners"]
    assert figures["optimal"]["success_rate"] == 1.0
    for name in PLANNERS:
        assert figures["optimal"]["mean_questions"] <= figures[name]["mean_questions"] + 1e-9
    assert figures["optimal"]["vs_optimal_pct"] == 0.0
    assert data["improvement_pct"]["optimal"]["enumeration"] > 0


def test_enumeration_formula_per_request() -> None:
    data = to_json(run_bench([EXAMPLES / "twenty-blocks.yaml"], BenchConfig(planners=("enumeration",))))
    scene = data["planners"]["enumeration"]["scenes"]["twenty-blocks"]
    assert abs(scene["mean_questions"] - (21 / 2 - 1 / 20)) < 1e-9


def test_episode_count_follows_scenes_md() -> None:
    result = run_bench([EXAMPLES / "snack-table.yaml"], BenchConfig(planners=("optimal",)))
    scene = load_scene(EXAMPLES / "snack-table.yaml")
    expected = sum(max(1, len(r.targets)) for r in scene.requests)
    assert len(result.records) == expected == 6


def test_malformed_file_is_reported_and_skipped(tmp_path: Path) -> None:
    shutil.copy(EXAMPLES / "four-cups.yaml", tmp_path / "four-cups.yaml")
    (tmp_path / "broken.yaml").write_text("name: broken\ndescription: x\nrequests: []\nobjects: []\n")
    result = run_bench([tmp_path], BenchConfig(planners=("optimal", "greedy")))
    assert len(result.skipped) == 1 and "broken.yaml: objects" in result.skipped[0]
    assert {r.scene for r in result.records} == {"four-cups"}


def test_jobs_give_the_same_figures() -> None:
    config = BenchConfig(planners=PLANNERS)
    one = to_json(run_bench([EXAMPLES], config, jobs=1))
    two = to_json(run_bench([EXAMPLES], config, jobs=2))

    def strip(data: dict) -> dict:  # type: ignore[type-arg]
        data = json.loads(json.dumps(data))
        for fig in data["planners"].values():
            fig.pop("seconds_per_episode")
        for record in data["episodes"]:
            record.pop("seconds")
        return data

    assert strip(one) == strip(two)


def test_cli_writes_json_and_plot(tmp_path: Path) -> None:
    out, plot = tmp_path / "bench.json", tmp_path / "bench.png"
    result = subprocess.run(
        [sys.executable, "-m", "whichone.cli", "bench", str(EXAMPLES), "--planner", "optimal",
         "enumeration", "--max-options", "3", "--json", str(out), "--plot", str(plot)],
        capture_output=True, text=True, timeout=300, check=False, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    assert "improvement %" in result.stdout
    data = json.loads(out.read_text())
    assert {"mode", "answers", "max_options", "planners"} <= set(data)
    for fig in data["planners"].values():
        assert {"episodes", "success_rate", "mean_questions", "max_questions", "vs_optimal_pct",
                "scenes"} <= set(fig)
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_cli_refuses_unknown_planner() -> None:
    result = subprocess.run([sys.executable, "-m", "whichone.cli", "bench", str(EXAMPLES),
                             "--planner", "oracle"], capture_output=True, text=True, timeout=60,
                            check=False, cwd=ROOT)
    assert result.returncode == 2 and "unknown planner 'oracle'" in result.stderr


def test_text_mode_reads_only_the_description_and_reports_figures() -> None:
    config = BenchConfig(planners=("optimal",), mode="text", grounding="rules")
    result = run_bench([EXAMPLES / "plum-pyramid.yaml", EXAMPLES / "snack-table.yaml"], config)
    data = to_json(result)
    figures = data["planners"]["optimal"]
    assert figures["episodes"] == 14 + 6
    assert data["mode"] == "text" and 0.0 <= figures["success_rate"] <= 1.0
    reading = data["language"]["plum-pyramid"]
    assert reading["count_accuracy"] == 1.0 and reading["grounding_recall"] == 1.0
    pyramid = figures["scenes"]["plum-pyramid"]
    assert pyramid["success_rate"] == 1.0  # the reader reads the pyramid; replay finds each plum
    assert abs(pyramid["mean_questions"] - 36 / 14) < 1e-4  # rounded to 4 places in JSON


def test_free_answers_in_objects_mode_reach_every_target_with_optimal() -> None:
    config = BenchConfig(planners=("optimal",), answers="free", seed=3)
    data = to_json(run_bench([EXAMPLES], config))
    figures = data["planners"]["optimal"]
    assert figures["success_rate"] == 1.0
    free_questions = [e["questions"] for e in data["episodes"]]
    tree = to_json(run_bench([EXAMPLES], BenchConfig(planners=("optimal",))))
    # Answers that settle more than was asked can only shorten the conversation.
    assert sum(free_questions) <= sum(e["questions"] for e in tree["episodes"])


def test_oracle_grounding_is_refused_in_text_mode() -> None:
    import pytest

    from whichone.errors import InputError

    with pytest.raises(InputError, match="oracle"):
        run_bench([EXAMPLES / "four-cups.yaml"], BenchConfig(planners=("optimal",), mode="text"))


def test_free_answers_never_deliver_a_wrong_object() -> None:
    """The invariant under varied English: any planner, every target, a truthful user."""
    config = BenchConfig(planners=PLANNERS, answers="free", seed=11)
    result = run_bench([EXAMPLES, ROOT / "benchmarks" / "scenes"], config)
    assert result.records
    wrong = [r for r in result.records if r.failure and r.failure.startswith("delivered ")
             and ", not " in r.failure]
    assert wrong == []
    assert all(r.success for r in result.records if r.planner == "optimal")


def test_text_mode_free_answers_replay_what_was_understood() -> None:
    """Answers that settle more than was asked are replayed as the robot understood them."""
    config = BenchConfig(planners=("optimal",), mode="text", answers="free", grounding="rules", seed=0)
    scenes = ROOT / "benchmarks" / "scenes"
    # With seed 0 some answers here add a second fact ("the red one, left"), which the
    # robot uses: replaying only the asked question would leave two objects.
    paths = [scenes / "lunch-table.yaml", scenes / "mug-row.yaml", scenes / "toy-cars.yaml", EXAMPLES]
    data = to_json(run_bench(paths, config))
    failed = [e for e in data["episodes"] if not e["success"]]
    assert not [e for e in failed if "the answers leave" in e["failure"]]  # the replay singles out
    # Toy cars: the reader places the small red car "at the front" before the big one "at
    # the front left", the truth the other way round; the user who reads the words names
    # its car by what tells it apart, and the judge (which pairs the cars by colour and
    # size) passes only the right car.
    assert failed == []


def test_attr_does_not_ask_colours_the_reader_assumed() -> None:
    """"Two of them are blue and two are green" says not which cup is which: the attr
    baseline once asked "blue or green?" on the reader's guess and delivered a wrong cup."""
    for answers in ("options", "free"):
        config = BenchConfig(planners=("attr",), mode="text", grounding="rules", answers=answers)
        result = run_bench([EXAMPLES / "four-cups.yaml"], config)
        assert result.records and all(r.success for r in result.records), answers


def test_each_episode_carries_its_dialogue_as_said() -> None:
    config = BenchConfig(planners=("optimal",), mode="objects", answers="free")
    data = to_json(run_bench([EXAMPLES / "four-cups.yaml"], config))
    for record in data["episodes"]:
        assert len(record["dialogue"]) == record["questions"]
        assert all(question.endswith("?") and answer for question, answer in record["dialogue"])
    assert any(record["dialogue"] for record in data["episodes"])


def test_a_question_where_nothing_fits_is_in_the_dialogue() -> None:
    from whichone.bench.episodes import Episode
    from whichone.bench.robot import Ask
    from whichone.bench.scoring import play
    from whichone.bench.users import OptionsUser
    from whichone.features.question import Option, Question, ValueIn

    scene = load_scene(EXAMPLES / "four-cups.yaml")
    ids = [o.id for o in scene.objects]
    question = Question(feature="attr:color", text="Which colour: blue or red?",
                        options=(Option("blue", frozenset(ids[:2]), ValueIn("attr:color", ("blue",))),
                                 Option("red", frozenset(ids[2:]), ValueIn("attr:color", ("red",)))))

    class AsksOnce:
        def turn(self) -> Ask:
            return Ask(question)

        def answer(self, option: int | None, text: str) -> None:
            raise AssertionError("no answer is given where nothing fits")

    outcome = play(Episode(scene, 0, None), AsksOnce(), OptionsUser(), "objects")
    assert outcome.failure == "asked a question although nothing fits"
    assert outcome.questions == len(outcome.dialogue) == 1
    assert outcome.dialogue[0][0] == "Which colour: blue or red?"


def test_where_nothing_fits_a_free_user_asked_anyway_says_none_of_those() -> None:
    """A person asked about things they do not want says so; the robot that then says
    nothing fits has done right, at the cost of the question."""
    from whichone.bench.episodes import Episode
    from whichone.bench.robot import Ask, Finish
    from whichone.bench.scoring import play
    from whichone.bench.users import FreeUser, NoAnswer, OptionsUser, UserAnswer
    from whichone.features.question import IsObject, Option, Question, ValueIn

    scene = load_scene(EXAMPLES / "four-cups.yaml")
    ids = [o.id for o in scene.objects]
    colours = Question(feature="attr:color", text="Which colour: blue or red?",
                       options=(Option("blue", frozenset(ids[:2]), ValueIn("attr:color", ("blue",))),
                                Option("red", frozenset(ids[2:]), ValueIn("attr:color", ("red",)))))
    pointing = Question(feature="pointing", text="Is it this one?",
                        options=(Option("this one", frozenset(ids[:1]),
                                        IsObject(ids[0], (0.0, 0.0, 0.0), True)),
                                 Option("another one", frozenset(ids[1:]),
                                        IsObject(ids[0], (0.0, 0.0, 0.0), False))))

    places = Question(feature="place", text="Where on the table: left, right or another part of the table?",
                      options=(Option("left", frozenset(ids[:1]), ValueIn("place", ("left",))),
                               Option("right", frozenset(ids[1:2]), ValueIn("place", ("right",))),
                               Option("another part of the table", frozenset(ids[2:]),
                                      ValueIn("place", ("middle",)))))

    other = Question(feature="attr:color", text="Which colour: red or another colour?",
                     options=(Option("red", frozenset(ids[2:]), ValueIn("attr:color", ("red",))),
                              Option("another colour", frozenset(ids[:2]), ValueIn("attr:color", ("blue",)))))
    asked = (colours, pointing, places, other)

    class AsksThenGivesUp:
        def __init__(self) -> None:
            self.heard: list[str] = []

        def turn(self) -> Ask | Finish:
            if len(self.heard) < len(asked):
                return Ask(asked[len(self.heard)])
            return Finish((), True, ())

        def answer(self, option: int | None, text: str) -> None:
            self.heard.append(text)

    session = AsksThenGivesUp()
    outcome = play(Episode(scene, 0, None), session, FreeUser(seed=3), "objects")
    assert outcome.success and outcome.questions == 4
    assert session.heard[0] == session.heard[2] == session.heard[3] == "none of those"
    assert session.heard[1].startswith(("no", "not"))
    # picking among options, the person says "another one" where the robot points, and has
    # no answer where every option is a candidate
    picks = OptionsUser()
    assert picks.answer_nothing(pointing) == UserAnswer(1, "another one", 1)
    assert isinstance(picks.answer_nothing(colours), NoAnswer)
