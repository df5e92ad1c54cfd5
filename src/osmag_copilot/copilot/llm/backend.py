"""LLM backends behind one interface: chat completions over HTTP, record and replay.

One setting picks the backend: ``offline`` (no model; the modules use their rules),
``openai:MODEL``, ``deepseek:MODEL``, ``ollama:[URL:]MODEL``, ``llamacpp:[URL:]MODEL``,
``openai-compatible:URL:MODEL`` or ``replay:FILE``. The API key comes only from the
environment (OPENAI_API_KEY, DEEPSEEK_API_KEY or OSMAG_LLM_API_KEY) and is never logged
or recorded.

Answers are bound to the caller's JSON schema where the server can do it (its dialect):
OpenAI ``response_format`` ``json_schema``; llama.cpp server ``json_schema``; Ollama's
native ``/api/chat`` ``format`` with the schema; DeepSeek and other OpenAI-compatible
servers JSON mode (``json_object``). A server that refuses the request's structured
output is asked again without it (and not asked for it again).
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

import requests

from ...errors import OsmAgError

Messages = Sequence[Dict[str, str]]


class LLMError(OsmAgError):
    """The model could not be asked or gave no usable answer (callers fall back)."""


@dataclass(frozen=True)
class LLMConfig:
    temperature: float = 0.0
    max_tokens: int = 1024
    timeout_s: float = 30.0
    retries: int = 3
    backoff_s: float = 1.0
    json_mode: bool = True


Schema = Optional[Dict[str, Any]]
DIALECTS = ("json_schema", "json_object", "llamacpp", "ollama")


class Backend:
    """Ask a chat model; returns the assistant's text (bound to ``schema`` if it can)."""

    name = "backend"

    def complete(self, messages: Messages, config: LLMConfig, schema: Schema = None) -> str:
        raise NotImplementedError


def structured(dialect: str, schema: Schema) -> Dict[str, Any]:
    """The request fields that bind the answer to ``schema`` in one server dialect."""
    if dialect == "ollama":
        return {"format": schema if schema else "json"}
    if dialect == "llamacpp" and schema:
        return {"json_schema": schema}
    if dialect == "json_schema" and schema:
        return {"response_format": {"type": "json_schema", "json_schema": {
            "name": "answer", "schema": schema, "strict": False}}}
    return {"response_format": {"type": "json_object"}}


class ChatCompletionsBackend(Backend):
    """OpenAI-compatible ``POST {base}/chat/completions`` (OpenAI, DeepSeek, vLLM,
    llama.cpp), or Ollama's ``POST {base}/api/chat`` (``dialect="ollama"``). Retries 429
    and 5xx with exponential backoff."""

    def __init__(self, base_url: str, model: str, api_key: Optional[str],
                 session: Optional[requests.Session] = None,
                 dialect: str = "json_object") -> None:
        if dialect not in DIALECTS:
            raise LLMError(f"unknown structured-output dialect {dialect!r}: {DIALECTS}")
        self.base_url, self.model, self.dialect = base_url.rstrip("/"), model, dialect
        self._key = api_key
        self.session = session or requests.Session()
        self.name = f"{self.base_url}:{model}"
        self._json_ok = True               # dropped after a server refuses structured output

    def _payload(self, messages: Messages, config: LLMConfig, json_mode: bool,
                 schema: Schema) -> Dict[str, Any]:
        body: Dict[str, Any] = {"model": self.model, "messages": list(messages)}
        if self.dialect == "ollama":
            body.update(stream=False, options={"temperature": config.temperature,
                                               "num_predict": config.max_tokens})
        else:
            body.update(temperature=config.temperature, max_tokens=config.max_tokens)
        if json_mode:
            body.update(structured(self.dialect, schema))
        return body

    def _url(self) -> str:
        return f"{self.base_url}/api/chat" if self.dialect == "ollama" else \
            f"{self.base_url}/chat/completions"

    def complete(self, messages: Messages, config: LLMConfig, schema: Schema = None) -> str:
        headers = {"Content-Type": "application/json"}
        if self._key:
            headers["Authorization"] = f"Bearer {self._key}"
        json_mode = config.json_mode and self._json_ok
        last = "no attempt"
        for attempt in range(config.retries + 1):
            try:
                r = self.session.post(self._url(),
                                      json=self._payload(messages, config, json_mode, schema),
                                      headers=headers, timeout=config.timeout_s)
            except requests.RequestException as err:
                last = f"{type(err).__name__}: {err}"
            else:
                if r.status_code == 200:
                    return _content(r)
                last = f"HTTP {r.status_code}: {r.text[:200]}"
                if r.status_code == 400 and json_mode and re.search(
                        r"response_format|json_schema|format", r.text):
                    json_mode, self._json_ok = False, False     # no structured output here
                    continue
                if r.status_code not in (429, 500, 502, 503, 504):
                    raise LLMError(f"{self.name}: {last}")
                retry_after = r.headers.get("Retry-After", "")
                if retry_after.replace(".", "", 1).isdigit():
                    time.sleep(min(float(retry_after), 30.0))
                    continue
            if attempt < config.retries:
                time.sleep(config.backoff_s * (2 ** attempt))
        raise LLMError(f"{self.name}: gave up after {config.retries + 1} attempts: {last}")


def _content(r: requests.Response) -> str:
    """The answer's text: chat completions' ``choices[0].message``, Ollama's ``message``."""
    try:
        doc = r.json()
        if "choices" not in doc and "message" in doc:
            return str(doc["message"]["content"])
        return str(doc["choices"][0]["message"]["content"])
    except (ValueError, KeyError, IndexError, TypeError) as err:
        raise LLMError(f"malformed chat-completions response: {err}") from err


def _request_key(messages: Messages, config: LLMConfig) -> str:
    blob = json.dumps({"messages": list(messages), "temperature": config.temperature},
                      sort_keys=True, ensure_ascii=False)
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()[:16]


class RecordingBackend(Backend):
    """Wraps a backend and appends each exchange to a cassette (JSON lines, no key)."""

    def __init__(self, inner: Backend, cassette: str) -> None:
        self.inner, self.path = inner, Path(cassette)
        self.name = f"record({inner.name})"

    def complete(self, messages: Messages, config: LLMConfig, schema: Schema = None) -> str:
        answer = self.inner.complete(messages, config, schema)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with self.path.open("a", encoding="utf-8") as fh:
            fh.write(json.dumps({"key": _request_key(messages, config),
                                 "backend": self.inner.name,
                                 "messages": list(messages), "response": answer},
                                ensure_ascii=False) + "\n")
        return answer


class ReplayBackend(Backend):
    """Answers from a cassette: the recorded answer of the same request, else in order."""

    def __init__(self, cassette: str) -> None:
        try:
            lines = Path(cassette).read_text(encoding="utf-8").splitlines()
            self.entries = [json.loads(x) for x in lines if x.strip()]
        except (OSError, json.JSONDecodeError) as err:
            raise LLMError(f"cannot read cassette {cassette}: {err}") from err
        self.by_key: Dict[str, List[str]] = {}
        for e in self.entries:
            self.by_key.setdefault(e["key"], []).append(e["response"])
        self.name = f"replay:{cassette}"

    def complete(self, messages: Messages, config: LLMConfig, schema: Schema = None) -> str:
        answers = self.by_key.get(_request_key(messages, config))
        if not answers:
            raise LLMError(f"{self.name}: no recorded answer for this request")
        return answers.pop(0) if len(answers) > 1 else answers[0]


_ENDPOINTS = {"openai": ("https://api.openai.com/v1", "OPENAI_API_KEY", "json_schema"),
              "deepseek": ("https://api.deepseek.com/v1", "DEEPSEEK_API_KEY", "json_object")}
LOCAL_SERVERS = {"ollama": ("http://127.0.0.1:11434", "ollama"),
                 "llamacpp": ("http://127.0.0.1:8080/v1", "llamacpp")}
_URL_MODEL = re.compile(r"^(https?://[^/:\s]+(?::\d+)?(?:/[^:\s]*)?):(.+)$")


def _url_and_model(rest: str, default_url: str) -> "tuple[str, str]":
    """'http://host:port/v1:MODEL' or 'MODEL' (model tags may hold colons: 'llama3:8b')."""
    m = _URL_MODEL.match(rest)
    return (m.group(1), m.group(2)) if m else (default_url, rest)


def make_backend(setting: str, record: Optional[str] = None) -> Optional[Backend]:
    """The backend a setting names; None for ``offline``."""
    setting = (setting or "offline").strip()
    kind, _, rest = setting.partition(":")
    backend: Optional[Backend]
    if kind == "offline":
        return None
    if kind in _ENDPOINTS:
        if not rest:
            raise LLMError(f"{kind}: give a model, e.g. {kind}:gpt-4o")
        url, env, dialect = _ENDPOINTS[kind]
        backend = ChatCompletionsBackend(url, rest, os.environ.get(env) or
                                         os.environ.get("OSMAG_LLM_API_KEY"), dialect=dialect)
    elif kind in LOCAL_SERVERS:
        default, dialect = LOCAL_SERVERS[kind]
        url, model = _url_and_model(rest, default)
        if not model:
            raise LLMError(f"{kind}:[URL:]MODEL, e.g. {kind}:{default}:llama3.1")
        backend = ChatCompletionsBackend(url, model, os.environ.get("OSMAG_LLM_API_KEY"),
                                         dialect=dialect)
    elif kind == "openai-compatible":
        url, sep, model = rest.rpartition(":")
        if not sep or not url or not model:
            raise LLMError("openai-compatible:URL:MODEL, e.g. "
                           "openai-compatible:http://127.0.0.1:11434/v1:llama3")
        backend = ChatCompletionsBackend(url, model, os.environ.get("OSMAG_LLM_API_KEY"))
    elif kind == "replay":
        backend = ReplayBackend(rest)
    else:
        raise LLMError(f"unknown LLM setting {setting!r}: offline, openai:MODEL, "
                       "deepseek:MODEL, ollama:[URL:]MODEL, llamacpp:[URL:]MODEL, "
                       "openai-compatible:URL:MODEL or replay:FILE")
    return RecordingBackend(backend, record) if record else backend
