#include "app/controllers/ompl_log.h"

#include <ompl/util/Console.h>

namespace sinergia::app {

struct OmplLogRouter::Handler : ompl::msg::OutputHandler {
    QPointer<widgets::LogView> view;
    void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override
    {
        widgets::LogView::Level l = widgets::LogView::Level::Info;
        if (level == ompl::msg::LOG_DEBUG || level == ompl::msg::LOG_DEV1 || level == ompl::msg::LOG_DEV2) l = widgets::LogView::Level::Debug;
        else if (level == ompl::msg::LOG_WARN) l = widgets::LogView::Level::Warning;
        else if (level == ompl::msg::LOG_ERROR) l = widgets::LogView::Level::Error;
        const QString message = "OMPL: " + QString::fromStdString(text);
        QPointer<widgets::LogView> target = view;
        if (target) QMetaObject::invokeMethod(target, [target, l, message] { if (target) target->append(l, message); }, Qt::QueuedConnection);
    }
};

OmplLogRouter::OmplLogRouter(widgets::LogView* view) : m_handler(std::make_unique<Handler>())
{
    m_handler->view = view;
    ompl::msg::useOutputHandler(m_handler.get());
    ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
}

OmplLogRouter::~OmplLogRouter()
{
    ompl::msg::restorePreviousOutputHandler();
}

}  // namespace sinergia::app
