// graspviz DownloadSender front end (anywidget ESM): "Save HTML" of a panel whose view is
// not the meshcat widget (lesson 02's SVG explorer, lesson 05's DMP plots). The kernel
// sends {type: "download", name, mime, id} with the page as one buffer; the browser saves
// it as a download, once per message id however many views of this widget the page shows.
// The widget itself shows nothing.

function bytes(buffer) {
  if (buffer instanceof ArrayBuffer) return new Uint8Array(buffer.slice(0));
  return new Uint8Array(buffer.buffer, buffer.byteOffset, buffer.byteLength).slice();
}

function render({ model, el }) {
  el.classList.add("graspviz-download-sender");
  el.style.display = "none";
  const G = globalThis;
  const onMessage = (msg, buffers) => {
    if (!msg || msg.type !== "download" || !buffers || !buffers.length) return;
    if (G.__graspvizDownloaded === msg.id) return;
    G.__graspvizDownloaded = msg.id;
    const blob = new Blob([bytes(buffers[0])], { type: msg.mime || "text/html" });
    const url = URL.createObjectURL(blob);
    const a = document.createElement("a");
    a.href = url;
    a.download = msg.name || "graspviz_figure.html";
    a.style.display = "none";
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 60000);
  };
  model.on("msg:custom", onMessage);
  return () => model.off("msg:custom", onMessage);
}

export default { render };
