# SPDX-License-Identifier: Apache-2.0
"""report.md (its plots as SVG files beside it) and the self-contained report.html."""


def md_table(header, rows):
    def cell(c):
        return str(c).replace("|", "\\|")
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def html_escape(s):
    return str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def html_table(header, rows):
    head = "".join(f"<th>{html_escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html_escape(c)}</td>" for c in r) + "</tr>"
                   for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def write_markdown(path, header, figures, sections):
    md = ["# rvr performance report\n"] + [f"{p}\n" for p in header]
    for title, head, rows, text in sections:
        md.append(f"## {title}\n\n{text}\n\n" + (md_table(head, rows) if rows else "(none)") +
                  "\n")
    md.append("## Plots\n")
    for f in figures:
        md.append(f"### {f['title']}\n\n![{f['title']}]({f['file']})\n\n{f['paragraph']}\n")
    with open(path, "w") as out:
        out.write("\n".join(md))


# Marks each figure drawn once the browser has laid its SVG out with a non-empty box and
# something in it; the page test (tests/app/test_perf_report.cpp) reads these marks.
CHECK_SCRIPT = """
<script>
window.rvrErrors = [];
window.addEventListener('error', function (e) { window.rvrErrors.push(String(e.message)); });
window.addEventListener('load', function () {
  var figures = document.querySelectorAll('figure.plot');
  var drawn = 0;
  figures.forEach(function (f) {
    var svg = f.querySelector('svg');
    var ok = false;
    if (svg) {
      var box = svg.getBoundingClientRect();
      var marks = svg.querySelectorAll('path, use').length;
      ok = box.width > 50 && box.height > 50 && marks > 5;
    }
    f.setAttribute('data-drawn', ok ? 'yes' : 'no');
    if (ok) drawn++;
  });
  document.body.setAttribute('data-figures', String(figures.length));
  document.body.setAttribute('data-drawn', String(drawn));
  document.body.setAttribute('data-errors', String(window.rvrErrors.length));
});
</script>
"""


def write_html(path, header, figures, sections):
    html = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>rvr performance report"
            "</title>",
            "<style>body{font-family:sans-serif;max-width:1150px;margin:2em auto;padding:0 1em}"
            "table{border-collapse:collapse;font-size:13px;margin:1em 0}"
            "td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}"
            "figure{margin:2em 0}figure svg{max-width:100%;height:auto}"
            "figcaption{font-size:14px;max-width:900px}</style></head><body>",
            "<h1>rvr performance report</h1>" +
            "".join(f"<p>{html_escape(p)}</p>" for p in header)]
    for f in figures:
        html.append(f"<figure class='plot'><h2>{html_escape(f['title'])}</h2>{f['svg']}"
                    f"<figcaption>{html_escape(f['paragraph'])}</figcaption></figure>")
    for title, head, rows, text in sections:
        html.append(f"<h2>{html_escape(title)}</h2><p>{html_escape(text)}</p>" +
                    (html_table(head, rows) if rows else "<p>(none)</p>"))
    html.append(CHECK_SCRIPT + "</body></html>")
    with open(path, "w") as out:
        out.write("\n".join(html) + "\n")
