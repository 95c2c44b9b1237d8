#pragma once

#include "widgets/log_view.h"

#include <QObject>
#include <QPointer>


namespace sinergia::app {

/// Routes OMPL's messages (from any thread) to a log view on the GUI thread while it lives.
class OmplLogRouter {
public:
    explicit OmplLogRouter(widgets::LogView* view);
    ~OmplLogRouter();
    OmplLogRouter(const OmplLogRouter&) = delete;
    OmplLogRouter& operator=(const OmplLogRouter&) = delete;

private:
    QPointer<widgets::LogView> m_view;
};

}  // namespace sinergia::app
