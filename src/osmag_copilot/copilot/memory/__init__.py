"""The copilot's memory: events, experience and the fleet's shared records, kept on disk.

- :mod:`.events`: an event (areas to avoid, hard or soft, and its window);
- :mod:`.event_book`: the tracked events, merged, bounded and persisted;
- :mod:`.experience` and :mod:`.experience_store`: traversal records per passage;
- :mod:`.fleet`: the records several robots share;
- :mod:`.json_file`: one locked, atomically replaced JSON file per store.

It imports only the map layer: everything above reads and writes through it.
"""
