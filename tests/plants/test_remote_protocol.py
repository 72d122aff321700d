"""The plant line protocol's parser, on tables of good and bad lines."""

import pytest

from asn.plants.remote.protocol import (
    MAX_LINE,
    Hello,
    NotProtocol,
    PlantRefused,
    ProtocolError,
    Request,
    format_error,
    format_greeting,
    format_hello,
    format_reply,
    format_request,
    parse_greeting,
    parse_hello,
    parse_reply,
    parse_request,
)

GOOD_REQUESTS = [
    ("SENSE", Request("SENSE", ())),
    ("SENSE\n", Request("SENSE", ())),
    ("SENSE\r\n", Request("SENSE", ())),
    ("EVAL", Request("EVAL", ())),
    ("ACT -1 0 1", Request("ACT", (-1, 0, 1))),
    ("ACT  -1 0   1 ", Request("ACT", (-1, 0, 1))),
    ("MOVE-TO 10 10 10", Request("MOVE-TO", (10, 10, 10))),
    ("MOVE-TO -32768 32767 0", Request("MOVE-TO", (-32768, 32767, 0))),
    ("MOVE-TO 007 -00 0", Request("MOVE-TO", (7, 0, 0))),
    ("GOAL", Request("GOAL", ())),
    ("GOAL 5 -5 0", Request("GOAL", (5, -5, 0))),
    ("STEPSIZE", Request("STEPSIZE", ())),
    ("STEPSIZE 3", Request("STEPSIZE", (3,))),
    ("BYE", Request("BYE", ())),
    ("HELLO 2", Request("HELLO", (2,))),
    ("HELLO 2 TOKEN s3cret", Request("HELLO", (2,))),
    (b"EVAL\n", Request("EVAL", ())),
]

BAD_REQUESTS = [
    ("", "empty request"),
    ("   ", "empty request"),
    ("sense", "unknown request: sense"),
    ("STEPS 10", "unknown request: STEPS"),
    ("10 STEPS", "unknown request: 10"),
    ("__import__('os').system('true')", "unknown request"),
    ("ACT", "ACT takes 3 values, not 0"),
    ("ACT 1 1", "ACT takes 3 values, not 2"),
    ("ACT 1 1 1 1", "ACT takes 3 values, not 4"),
    ("SENSE 1", "SENSE takes 0 values, not 1"),
    ("EVAL 0", "EVAL takes 0 values, not 1"),
    ("GOAL 1 2", "GOAL takes 0 or 3 values, not 2"),
    ("STEPSIZE 1 2", "STEPSIZE takes 0 or 1 values, not 2"),
    ("BYE now", "BYE takes 0 values, not 1"),
    ("HELLO 1", "protocol version 1, not 2"),
    ("HELLO", "HELLO takes a version and TOKEN t: HELLO 2 TOKEN t"),
    ("HELLO 2 KEY s3cret", "HELLO takes a version and TOKEN t: HELLO 2 TOKEN t"),
    ("HELLO 2 TOKEN " + "x" * 65, "a token is 1 to 64 printable characters, no spaces"),
    ("MOVE-TO 32768 0 0", "out of range: 32768"),
    ("MOVE-TO -32769 0 0", "out of range: -32769"),
    ("MOVE-TO 99999 0 0", "out of range: 99999"),
    ("MOVE-TO 100000 0 0", "not a number: 100000"),
    ("ACT +1 0 0", "not a number: +1"),
    ("ACT 1.0 0 0", "not a number: 1.0"),
    ("ACT 0x1 0 0", "not a number: 0x1"),
    ("ACT - 0 0", "not a number: -"),
    ("ACT 1e3 0 0", "not a number: 1e3"),
    ("ACT ١ 0 0", "not printable ASCII"),
    (b"SENSE\x00", "not printable ASCII"),
    (b"SENSE\xff\n", "not printable ASCII"),
    (b"SENSE\x7f", "not printable ASCII"),  # DEL: one past "~"
    (b"SENSE\x1f", "not printable ASCII"),  # one below the space
    ("ACT -1\t0 1", "not printable ASCII"),  # fields are separated by spaces only
    ("SENSE\t", "not printable ASCII"),
    ("ACT ~ 0 0", "not a number: ~"),  # "~" is printable
    ("ACT } 0 0", "not a number: }"),
    ("SENSE\nEVAL", "more than one line"),
    ("SENSE\rEVAL", "more than one line"),
    ("MOVE-TO " + "0" * (MAX_LINE - 8), "line too long"),
]


@pytest.mark.parametrize("line, expected", GOOD_REQUESTS)
def test_good_requests(line, expected):
    assert parse_request(line, joints=3) == expected


@pytest.mark.parametrize("line, message", BAD_REQUESTS)
def test_bad_requests(line, message):
    with pytest.raises(ProtocolError) as caught:
        parse_request(line, joints=3)
    assert str(caught.value).startswith(message)


@pytest.mark.parametrize(
    "line, drops",
    [
        ("POST / HTTP/1.1", True),
        ("Host: 127.0.0.1:7000", True),
        ("sense", True),
        (b"SENSE\xff", True),
        ("HELLO 1", True),
        ("HELLO", True),
        ("", False),
        ("ACT 1 1", False),
        ("MOVE-TO 40000 0 0", False),
        ("ACT x 0 0", False),
    ],
)
def test_a_line_that_is_not_the_protocol_is_told_from_a_refusal(line, drops):
    with pytest.raises(ProtocolError) as caught:
        parse_request(line, joints=3)
    assert isinstance(caught.value, NotProtocol) == drops


HELLOS = [
    ("HELLO 2", Hello(2, None)),
    ("HELLO 2\r\n", Hello(2, None)),
    ("HELLO 2 TOKEN s3cret", Hello(2, "s3cret")),
    ("HELLO  2  TOKEN  a-b_c.d/e", Hello(2, "a-b_c.d/e")),
    ("HELLO 2 TOKEN " + "t" * 64, Hello(2, "t" * 64)),
]
BAD_HELLOS = [
    ("POST / HTTP/1.1", "expected HELLO 2 first"),
    ("", "expected HELLO 2 first"),
    ("SENSE", "expected HELLO 2 first"),
    ("HELLO", "HELLO takes a version and TOKEN t"),
    ("HELLO 2 TOKEN", "HELLO takes a version and TOKEN t"),
    ("HELLO 2 s3cret", "HELLO takes a version and TOKEN t"),
    ("HELLO 1", "protocol version 1, not 2"),
    ("HELLO 1 TOKEN s3cret", "protocol version 1, not 2"),
    ("HELLO 2 TOKEN " + "t" * 65, "a token is 1 to 64 printable characters"),
    ("HELLO\t2", "not printable ASCII"),
    ("HELLO 2 TOKEN\ts3cret", "not printable ASCII"),
]


@pytest.mark.parametrize("line, hello", HELLOS)
def test_hellos(line, hello):
    assert parse_hello(line) == hello


@pytest.mark.parametrize("line, message", BAD_HELLOS)
def test_bad_hellos(line, message):
    with pytest.raises(ProtocolError) as caught:
        parse_hello(line)
    assert str(caught.value).startswith(message)


@pytest.mark.parametrize("token", [None, "s3cret", "t" * 64])
def test_the_hello_the_driver_sends_fits_and_reads_back(token):
    line = format_hello(token)
    assert len(line) <= MAX_LINE and parse_hello(line) == Hello(2, token)


@pytest.mark.parametrize("token", ["", "two words", "t" * 65, "caf\u00e9"])
def test_a_bad_token_is_never_sent(token):
    with pytest.raises(ProtocolError, match="a token is 1 to 64 printable characters"):
        format_hello(token)


def test_an_unknown_word_is_quoted_to_sixteen_characters():
    with pytest.raises(ProtocolError) as caught:
        parse_request("Q" * 30, joints=3)
    assert str(caught.value) == "unknown request: " + "Q" * 16


def test_a_bad_number_is_quoted_to_twelve_characters():
    with pytest.raises(ProtocolError) as caught:
        parse_request("ACT " + "x" * 30 + " 0 0", joints=3)
    assert str(caught.value) == "not a number: " + "x" * 12


def test_the_longest_line_that_fits():
    line = "MOVE-TO " + " ".join(["-32768"] * 3)
    padded = line + " " * (MAX_LINE - 1 - len(line)) + "\n"
    assert len(padded) == MAX_LINE
    assert parse_request(padded, joints=3).values == (-32768,) * 3
    with pytest.raises(ProtocolError, match="line too long"):
        parse_request(" " + padded, joints=3)


def test_the_joint_count_sets_the_arity():
    assert parse_request("ACT 1 -1", joints=2) == Request("ACT", (1, -1))
    with pytest.raises(ProtocolError, match="ACT takes 2 values, not 3"):
        parse_request("ACT 1 -1 0", joints=2)
    nine = "MOVE-TO " + " ".join(["-32768"] * 9) + "\n"
    assert len(nine) <= MAX_LINE
    assert parse_request(nine, joints=9).values == (-32768,) * 9


GOOD_REPLIES = [
    ("POS 10 4 6", "SENSE", (10, 4, 6)),
    ("POS -1 -2 -3\r\n", "ACT", (-1, -2, -3)),
    ("POS 0 0 0", "MOVE-TO", (0, 0, 0)),
    ("DIST 152", "EVAL", (152,)),
    ("DIST -29236", "EVAL", (-29236,)),
    ("GOAL 0 0 0", "GOAL", (0, 0, 0)),
    ("STEPSIZE 1", "STEPSIZE", (1,)),
    ("BYE", "BYE", ()),
]

BAD_REPLIES = [
    ("", "SENSE", "expected POS"),
    ("DIST 3", "SENSE", "expected POS"),
    ("POS 1 2", "SENSE", "POS with 2 values"),
    ("POS 1 2 3 4", "ACT", "POS with 4 values"),
    ("DIST", "EVAL", "DIST with 0 values"),
    ("DIST 40000", "EVAL", "out of range: 40000"),
    ("DIST 1.5", "EVAL", "not a number: 1.5"),
    ("pos 1 2 3", "SENSE", "expected POS"),
    ("OK", "MOVE-TO", "expected POS"),
    ("GOAL 1 2 3", "STEPSIZE", "expected STEPSIZE"),
    ("\x1b[2J", "SENSE", "not printable ASCII"),
]


@pytest.mark.parametrize("line, request_word, values", GOOD_REPLIES)
def test_good_replies(line, request_word, values):
    assert parse_reply(line, request_word, joints=3) == values


@pytest.mark.parametrize("line, request_word, message", BAD_REPLIES)
def test_bad_replies(line, request_word, message):
    with pytest.raises(ProtocolError) as caught:
        parse_reply(line, request_word, joints=3)
    assert str(caught.value).startswith(message)


@pytest.mark.parametrize(
    "line, text",
    [("ERR busy", "busy"), ("ERR", "error"), ("ERR out of range: 40000", "out of range: 40000")],
)
def test_err_replies_are_refusals(line, text):
    with pytest.raises(PlantRefused) as caught:
        parse_reply(line, "SENSE", joints=3)
    assert str(caught.value) == text


GREETINGS = [
    ("ASN-PLANT 2 JOINTS 3", 3),
    ("ASN-PLANT 2 JOINTS 3\r\n", 3),
    ("ASN-PLANT 2 JOINTS 1", 1),
    ("ASN-PLANT 2 JOINTS 9", 9),
]

BAD_GREETINGS = [
    ("", "not an ASN-PLANT greeting"),
    ("HELLO", "not an ASN-PLANT greeting"),
    ("ASN-PLANT 2 JOINTS", "not an ASN-PLANT greeting"),
    ("ASN-PLANT 2 ARMS 3", "not an ASN-PLANT greeting"),
    ("ASN-PLANT 1 JOINTS 3", "protocol version 1, not 2"),
    ("ASN-PLANT 2 JOINTS 0", "joint count 0 not in 1..9"),
    ("ASN-PLANT 2 JOINTS 10", "joint count 10 not in 1..9"),
    ("ASN-PLANT 2 JOINTS three", "joint count three"),
    ("Grbl 1.1h ['$' for help]", "not an ASN-PLANT greeting"),
]


@pytest.mark.parametrize("line, joints", GREETINGS)
def test_greetings(line, joints):
    assert parse_greeting(line) == joints


@pytest.mark.parametrize("line, message", BAD_GREETINGS)
def test_bad_greetings(line, message):
    with pytest.raises(ProtocolError) as caught:
        parse_greeting(line)
    assert str(caught.value).startswith(message)


def test_busy_greeting_is_a_refusal():
    with pytest.raises(PlantRefused) as caught:
        parse_greeting("ERR busy\n")
    assert str(caught.value) == "busy"


@pytest.mark.parametrize(
    "line, message",
    [
        ("ASN-PLANT 1234567890 JOINTS 3", "protocol version 12345678, not 2"),
        ("ASN-PLANT 2 JOINTS 1234567890", "joint count 12345678 not in 1..9"),
    ],
)
def test_greeting_fields_are_quoted_to_eight_characters(line, message):
    with pytest.raises(ProtocolError) as caught:
        parse_greeting(line)
    assert str(caught.value) == message


FORMATS = [
    (format_request("ACT", (-1, 0, 1)), "ACT -1 0 1\n"),
    (format_request("SENSE"), "SENSE\n"),
    (format_reply("DIST", (300,)), "DIST 300\n"),
    (format_greeting(3), "ASN-PLANT 2 JOINTS 3\n"),
    (format_error("plant: move refused"), "ERR plant: move refused\n"),
    (format_error("tab\tand\x07bell"), "ERR tab and bell\n"),
    (format_error(""), "ERR error\n"),
    (format_error("é"), "ERR error\n"),
    (format_error("a~b !"), "ERR a~b !\n"),
]


@pytest.mark.parametrize("made, expected", FORMATS)
def test_formats(made, expected):
    assert made == expected


def test_an_error_line_always_fits():
    line = format_error("x" * 500)
    assert len(line) == MAX_LINE and line.endswith("\n")
    with pytest.raises(PlantRefused):
        parse_reply(line, "EVAL", joints=3)


@pytest.mark.parametrize(
    "word, values",
    [
        ("SENSE", ()),
        ("ACT", (1, -1, 0)),
        ("MOVE-TO", (-32768, 32767, 5)),
        ("GOAL", (1, 2, 3)),
        ("STEPSIZE", (7,)),
        ("EVAL", ()),
        ("BYE", ()),
    ],
)
def test_what_the_driver_sends_the_server_reads(word, values):
    assert parse_request(format_request(word, values), joints=3) == (word, values)
