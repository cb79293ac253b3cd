"""The report as a list of blocks, rendered to Markdown and to HTML (which embeds the figures)."""
import base64
import html
import os


class Document:
    def __init__(self):
        self.blocks = []

    def h(self, level, text):
        self.blocks.append(("h", level, text))

    def p(self, text):
        self.blocks.append(("p", text))

    def pre(self, text):
        self.blocks.append(("pre", text))

    def table(self, header, rows):
        self.blocks.append(("table", header, rows))

    def img(self, path, alt):
        self.blocks.append(("img", path, alt))

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2])
            elif b[0] == "p":
                out.append(b[1])
            elif b[0] == "pre":
                out.append("```\n" + b[1].rstrip("\n") + "\n```")
            elif b[0] == "table":
                rows = [b[1]] + [["---"] * len(b[1])] + b[2]
                out.append("\n".join("| " + " | ".join(str(c) for c in r) + " |" for r in rows))
            elif b[0] == "img":
                out.append(f"![{b[2]}]({os.path.basename(b[1])})")
        return "\n\n".join(out) + "\n"

    def html(self, title):
        out = [f"<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{html.escape(title)}"
               "</title><style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;}"
               "table{border-collapse:collapse;font-size:12px;}td,th{border:1px solid #ccc;"
               "padding:2px 6px;text-align:right;}pre{background:#f4f4f4;padding:8px;"
               "overflow-x:auto;}img{max-width:100%;}</style></head><body>"]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{html.escape(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                out.append(f"<p>{inline(b[1])}</p>")
            elif b[0] == "pre":
                out.append(f"<pre>{html.escape(b[1])}</pre>")
            elif b[0] == "table":
                t = ["<table><tr>" + "".join(f"<th>{inline(str(c))}</th>" for c in b[1]) + "</tr>"]
                for r in b[2]:
                    t.append("<tr>" + "".join(f"<td>{inline(str(c))}</td>" for c in r) + "</tr>")
                out.append("\n".join(t) + "</table>")
            elif b[0] == "img":
                with open(b[1], "rb") as f:
                    data = base64.b64encode(f.read()).decode()
                out.append(f"<p><img alt=\"{html.escape(b[2])}\" "
                           f"src=\"data:image/png;base64,{data}\"></p>")
        out.append("</body></html>\n")
        return "\n".join(out)


def inline(text):
    """Escapes text and renders `code` and **bold** spans."""
    s = html.escape(text)
    parts = s.split("`")
    s = "".join(f"<code>{p}</code>" if i % 2 else p for i, p in enumerate(parts))
    parts = s.split("**")
    return "".join(f"<b>{p}</b>" if i % 2 else p for i, p in enumerate(parts))
