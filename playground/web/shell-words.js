// Splits a command line into words the way a POSIX shell does for plain words and quotes
// ('...', "...", backslash escapes): only for typing commands; the pages pass argument arrays.
'use strict';
function shellWords(line) {
  const words = [];
  let cur = null;
  for (let i = 0; i < line.length; ++i) {
    const c = line[i];
    if (c === "'") {
      const j = line.indexOf("'", i + 1);
      if (j < 0) throw new Error('unterminated quote');
      cur = (cur || '') + line.slice(i + 1, j);
      i = j;
    } else if (c === '"') {
      cur = cur || '';
      for (++i; i < line.length && line[i] !== '"'; ++i) {
        if (line[i] === '\\' && i + 1 < line.length) ++i;
        cur += line[i];
      }
      if (i >= line.length) throw new Error('unterminated quote');
    } else if (c === '\\' && i + 1 < line.length) {
      cur = (cur || '') + line[++i];
    } else if (/\s/.test(c)) {
      if (cur !== null) words.push(cur);
      cur = null;
    } else {
      cur = (cur || '') + c;
    }
  }
  if (cur !== null) words.push(cur);
  return words;
}
