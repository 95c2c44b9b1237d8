#include "app/controllers/ompl_log.h"

#include "core/planning/ompl_log.h"

namespace sinergia::app {
namespace {
const OmplLogRouter* g_current = nullptr;  ///< the router OMPL's sink points to (GUI thread only)
}  // namespace

OmplLogRouter::OmplLogRouter(widgets::LogView* view) : m_view(view)
{
    // OMPL speaks from planner threads: the message crosses to the GUI thread queued
    planning::setOmplLogSink(
        [target = m_view](planning::LogLevel level, const std::string& text) {
            widgets::LogView::Level l = level == planning::LogLevel::Error     ? widgets::LogView::Level::Error
                                        : level == planning::LogLevel::Warning ? widgets::LogView::Level::Warning
                                        : level == planning::LogLevel::Info    ? widgets::LogView::Level::Info
                                                                               : widgets::LogView::Level::Debug;
            const QString message = "OMPL: " + QString::fromStdString(text);
            QMetaObject::invokeMethod(target, [target, l, message] { if (target) target->append(l, message); }, Qt::QueuedConnection);
        },
        planning::LogLevel::Info);
    g_current = this;
}

OmplLogRouter::~OmplLogRouter()
{
    if (g_current != this) return;  // a newer window took the sink over
    planning::setOmplLogSink({});  // back to standard error
    g_current = nullptr;
}

}  // namespace sinergia::app
