//! Export buttons: copy a text to the clipboard, or download it as a file. The text is made
//! only when the button is clicked. The last text copied goes to the test hook (`lastCopy`).

use crate::views::ViewContext;

/// A small "copy" button; on click `text()` goes to the clipboard (eframe's web runner writes
/// it with `navigator.clipboard.writeText`). `name` is its widget name for the test hook.
pub(crate) fn copy_button(
    ui: &mut egui::Ui,
    cx: &mut ViewContext<'_>,
    name: &str,
    label: &str,
    text: &dyn Fn() -> String,
) {
    let r = ui.small_button(label);
    cx.widgets.mark(name, r.rect);
    if r.clicked() {
        let t = text();
        ui.ctx().copy_text(t.clone());
        *cx.copied = Some(t);
    }
}

/// A small "download" button saving `text()` as `file`; absent where the host cannot
/// download (natively).
pub(crate) fn download_button(
    ui: &mut egui::Ui,
    cx: &mut ViewContext<'_>,
    name: &str,
    file: &str,
    text: &dyn Fn() -> String,
) {
    let Some(download) = cx.download else { return };
    let r = ui.small_button("download CSV");
    cx.widgets.mark(name, r.rect);
    if r.clicked() {
        download(file, &text());
    }
}
