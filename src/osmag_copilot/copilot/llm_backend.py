"""LLM backends behind one interface: chat completions over HTTP, record and replay.

One setting picks the backend: ``offline`` (no model; the modules use their rules),
``openai:MODEL``, ``deepseek:MODEL``, ``openai-compatible:URL:MODEL`` or ``replay:FILE``.
The API key comes only from the environment (OPENAI_API_KEY, DEEPSEEK_API_KEY or
OSMAG_LLM_API_KEY) and is never logged or recorded.
"""
from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

import requests

from ..errors import OsmAgError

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


class Backend:
    """Ask a chat model; returns the assistant's text."""

    name = "backend"

    def complete(self, messages: Messages, config: LLMConfig) -> str:
        raise NotImplementedError


class ChatCompletionsBackend(Backend):
    """OpenAI-compatible ``POST {base}/chat/completions`` (OpenAI, DeepSeek, Ollama,
    vLLM, llama.cpp). Retries 429 and 5xx with exponential backoff."""

    def __init__(self, base_url: str, model: str, api_key: Optional[str],
                 session: Optional[requests.Session] = None) -> None:
        self.base_url, self.model = base_url.rstrip("/"), model
        self._key = api_key
        self.session = session or requests.Session()
        self.name = f"{self.base_url}:{model}"
        self._json_ok = True               # dropped after a server refuses response_format

    def _payload(self, messages: Messages, config: LLMConfig, json_mode: bool
                 ) -> Dict[str, Any]:
        body: Dict[str, Any] = {"model": self.model, "messages": list(messages),
                                "temperature": config.temperature,
                                "max_tokens": config.max_tokens}
        if json_mode:
            body["response_format"] = {"type": "json_object"}
        return body

    def complete(self, messages: Messages, config: LLMConfig) -> str:
        headers = {"Content-Type": "application/json"}
        if self._key:
            headers["Authorization"] = f"Bearer {self._key}"
        json_mode = config.json_mode and self._json_ok
        last = "no attempt"
        for attempt in range(config.retries + 1):
            try:
                r = self.session.post(f"{self.base_url}/chat/completions",
                                      json=self._payload(messages, config, json_mode),
                                      headers=headers, timeout=config.timeout_s)
            except requests.RequestException as err:
                last = f"{type(err).__name__}: {err}"
            else:
                if r.status_code == 200:
                    return _content(r)
                last = f"HTTP {r.status_code}: {r.text[:200]}"
                if r.status_code == 400 and json_mode and "response_format" in r.text:
                    json_mode, self._json_ok = False, False     # no JSON mode here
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
    try:
        doc = r.json()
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

    def complete(self, messages: Messages, config: LLMConfig) -> str:
        answer = self.inner.complete(messages, config)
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

    def complete(self, messages: Messages, config: LLMConfig) -> str:
        answers = self.by_key.get(_request_key(messages, config))
        if not answers:
            raise LLMError(f"{self.name}: no recorded answer for this request")
        return answers.pop(0) if len(answers) > 1 else answers[0]


_ENDPOINTS = {"openai": ("https://api.openai.com/v1", "OPENAI_API_KEY"),
              "deepseek": ("https://api.deepseek.com/v1", "DEEPSEEK_API_KEY")}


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
        url, env = _ENDPOINTS[kind]
        backend = ChatCompletionsBackend(url, rest, os.environ.get(env) or
                                         os.environ.get("OSMAG_LLM_API_KEY"))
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
                       "deepseek:MODEL, openai-compatible:URL:MODEL or replay:FILE")
    return RecordingBackend(backend, record) if record else backend
