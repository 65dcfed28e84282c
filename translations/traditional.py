"""Traditional Chinese for Taiwan (zh-TW), made from the Simplified (zh-CN) by OpenCC.

OpenCC's ``s2twp`` converts the characters and the phrasing (软件 → 軟體, 默认 → 預設).
Where its choice differs from the term the course uses in Taiwan (the source tutorial's
own words: 純量 for scalar, not 標量; 內積, 正規化, 萬向鎖), the glossary's zh_TW column
wins: each glossary term of two or more characters that OpenCC renders otherwise is put
right after the conversion. (A one-character term, such as 模 for the norm, is left to
OpenCC: replacing one character would also change the words it is part of.)

The terms are put right in one pass, longest first, and a term OpenCC already renders as the
course does is kept whole: so two terms can trade places (Taiwan reads 列 as a row and 行 as a
column, the reverse of the mainland, so 列向量 and 行向量 swap), and 平行向量 keeps its 行向量.
"""

import csv
import re
from functools import cache
from pathlib import Path

import opencc

GLOSSARY = Path(__file__).resolve().parent / "glossary.tsv"


@cache
def _converter():
    return opencc.OpenCC("s2twp")


@cache
def overrides():
    """[(what OpenCC makes of a zh_CN term, the zh_TW term the course uses)], longest first."""
    pairs = {}
    with GLOSSARY.open(encoding="utf-8") as file:
        for row in csv.DictReader(file, delimiter="\t"):
            simplified, traditional = row["zh_CN"].split(" / "), row["zh_TW"].split(" / ")
            for cn, tw in zip(simplified, traditional):
                cn, tw = _plain(cn), _plain(tw)
                converted = _converter().convert(cn)
                if len(cn) >= 2 and (converted != tw or converted not in pairs):
                    pairs[converted] = tw  # (itself when OpenCC agrees: kept whole, see to_traditional)
    return sorted(pairs.items(), key=lambda pair: -len(pair[0]))


@cache
def _terms():
    """Every override as one alternation, longest first: at each place the longest term wins."""
    return re.compile("|".join(re.escape(opencc_word) for opencc_word, _ in overrides()))


def _plain(term):
    """A glossary term without its parenthesised English name: 线性插值（lerp） → 线性插值."""
    return term.split("（")[0].strip()


def to_traditional(text):
    """zh-CN text in zh-TW: OpenCC's s2twp, then the glossary's terms."""
    converted = _converter().convert(text)
    course_words = dict(overrides())
    # one pass, so that no replacement is replaced again (列向量 → 行向量 must not come back)
    return _terms().sub(lambda match: course_words[match.group(0)], converted)
